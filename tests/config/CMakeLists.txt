furrow_test(furrow_config_tests
  SOURCES config_test.cpp field_table_test.cpp readme_test.cpp camera_files_test.cpp
    ros_calibration_file_test.cpp
  DEPS furrow_config furrow_calibration)

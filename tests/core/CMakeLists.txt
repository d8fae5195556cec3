furrow_test(furrow_core_tests
  SOURCES pose_test.cpp stereo_camera_test.cpp errors_test.cpp stopwatch_test.cpp statistics_test.cpp
          atomic_file_test.cpp json_test.cpp format_test.cpp staged_output_test.cpp image_bytes_test.cpp
          excerpt_test.cpp temp_files_test.cpp
  DEPS furrow_core opencv_imgcodecs)

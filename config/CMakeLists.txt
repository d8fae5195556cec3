# config/ is the only code that reads YAML. Two libraries:
#  - furrow_calibration: camera calibration files (config/cameras/, a log's calib.yaml, EuRoC
#    sensor.yaml, ROS stereo YAML); the dataset readers use it, so it sits low, beside core.
#  - furrow_config: every module's parameters from a config file, derived from the field
#    descriptors each module declares beside its config struct; the top of the library stack.
if(TARGET yaml-cpp::yaml-cpp)
  set(FURROW_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(FURROW_YAML_TARGET yaml-cpp)
endif()

furrow_library(furrow_calibration
  SOURCES src/camera_files.cpp src/yaml_util.cpp
  PUBLIC_DEPS furrow_core
  PRIVATE_DEPS ${FURROW_YAML_TARGET})

furrow_library(furrow_config
  SOURCES src/config.cpp src/tables.cpp src/field_table.cpp
  PUBLIC_DEPS furrow_core furrow_calibration furrow_datasets furrow_slam furrow_frontend
              furrow_loop furrow_backend
  PRIVATE_DEPS ${FURROW_YAML_TARGET})

furrow_library(furrow_core
  SOURCES src/pose.cpp src/stereo_camera.cpp src/errors.cpp src/stopwatch.cpp src/atomic_file.cpp
          src/json.cpp src/progress.cpp src/statistics.cpp src/format.cpp src/revisit.cpp
          src/config_fields.cpp src/staged_output.cpp src/image_bytes.cpp src/excerpt.cpp
          src/temp_files.cpp
  PUBLIC_DEPS Eigen3::Eigen opencv_core)

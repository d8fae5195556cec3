# furrow_sim: synthetic stereo field with exact ground truth.
furrow_library(furrow_sim
  SOURCES src/simulator.cpp src/noise.cpp src/primitives.cpp src/ground.cpp src/shading.cpp
          src/shadow_map.cpp src/world_build.cpp src/world_surroundings.cpp src/world_info.cpp
          src/path.cpp src/revisits.cpp src/view.cpp src/renderer.cpp src/sensor.cpp
          src/sensor_model.cpp
  PUBLIC_DEPS furrow_core
  PRIVATE_DEPS opencv_imgproc Threads::Threads)
# sqrt as one instruction (no errno); results are unchanged (IEEE sqrt is exactly rounded).
target_compile_options(furrow_sim PRIVATE -fno-math-errno)

furrow_test(furrow_sim_tests
  SOURCES simulator_test.cpp revisits_test.cpp sensor_test.cpp
  DEPS furrow_sim opencv_features2d opencv_imgproc)
# sensor_test checks the sensor effects (sim/src/sensor.hpp) on synthetic images too.
target_include_directories(furrow_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

# Geometry and realism render dozens of full-size frames (minutes under the sanitizers): e2e;
# the renderer uses every hardware thread (2 on CI).
furrow_test(furrow_sim_e2e_tests
  SOURCES geometry_test.cpp realism_test.cpp
  DEPS furrow_sim opencv_features2d opencv_imgproc
  LABEL e2e PROCESSORS 2)

cmake_minimum_required(VERSION 3.16)
project(furrow VERSION 0.1.0 LANGUAGES CXX)

option(FURROW_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(FURROW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FURROW_BUILD_BENCH "Build the benchmark programs of bench/" ON)
# The test pass of ./furrow.sh runs the e2e label in Release and the unit label under the
# sanitizers: its Release build need not compile the unit tests (~90 s of CI on 2 cores).
option(FURROW_E2E_ONLY "Build and register only the tests labelled e2e" OFF)
# libFuzzer targets of fuzz/ (clang only; ./furrow.sh fuzz). Without it the same targets are
# unit tests through our own driver (fuzz/replay_main.cpp).
option(FURROW_FUZZ "Build the fuzz targets with libFuzzer, ASan and UBSan (clang)" OFF)

if(FURROW_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FURROW_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
if(FURROW_FUZZ AND FURROW_SANITIZE)
  message(FATAL_ERROR "FURROW_FUZZ already builds with the sanitizers: drop FURROW_SANITIZE")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(FurrowTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # .yml.gz vocabularies (zlib1g-dev, a dependency of OpenCV too)
include(FurrowRosbag)
if(FURROW_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# Libraries in dependency order (README "Layout"): each may use only those above it.
add_subdirectory(core)
add_subdirectory(frontend)
add_subdirectory(vocab)
add_subdirectory(backend)
add_subdirectory(eval)
add_subdirectory(sim)
add_subdirectory(loop)
add_subdirectory(slam)
add_subdirectory(config)
add_subdirectory(datasets)
add_subdirectory(report)
add_subdirectory(apps)
add_subdirectory(fuzz)
if(FURROW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(FURROW_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# furrow_target_settings(<target>): C++17 and warnings-as-errors, applied to every furrow target.
# This is the one place compile options are set; there are no global CMAKE_CXX_FLAGS.
function(furrow_target_settings target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough)
  if(FURROW_SANITIZE)
    # -O1 -g1, as the sanitizers' documentation advises: line tables are all a report needs
    # (full debug info doubles the build time of the Debug pass), and -O1 runs the instrumented
    # tests about twice as fast as -O0. Assertions stay on (Debug: no NDEBUG).
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all -O1 -g1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(FURROW_FUZZ)
    # Coverage for libFuzzer and the sanitizers in every library a fuzz target uses; the targets
    # themselves add -fsanitize=fuzzer at link time (fuzz/CMakeLists.txt). Warnings that only
    # clang gives (-Wdouble-promotion on float arguments) are shown but do not stop this build:
    # the gcc builds are the ones that keep the code free of warnings.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=all -fno-omit-frame-pointer
                                             -Wno-error)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Precompiled headers: the third-party headers every test parses (GoogleTest, Eigen, OpenCV core)
# are compiled once into furrow_test_pch and reused by every test executable; the executable has
# its own (CLI11). They change no code, only how often the compiler parses those headers: most
# of the build time of the tests and the commands. -DFURROW_PCH=OFF builds without.
option(FURROW_PCH "Precompile third-party headers of the tests and the furrow executable" ON)
# furrow_test_settings(<target>): furrow_target_settings plus, in optimised builds, -O1 for the
# test code itself: the libraries under test keep their -O3, the tests' own code (fixtures,
# checks) compiles in about half the time and runs as fast where it matters (it calls the
# libraries). IEEE arithmetic is the same at any -O (no -ffast-math, no FMA contraction).
function(furrow_test_settings target)
  furrow_target_settings(${target})
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endfunction()

function(furrow_test_pch target)
  if(NOT FURROW_PCH)
    return()
  endif()
  if(NOT TARGET furrow_test_pch)
    add_library(furrow_test_pch STATIC ${PROJECT_SOURCE_DIR}/tests/support/pch.cpp)
    target_link_libraries(furrow_test_pch PRIVATE GTest::gtest Eigen3::Eigen opencv_core)
    furrow_test_settings(furrow_test_pch)
    target_precompile_headers(furrow_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core>
                              <Eigen/Geometry> <opencv2/core.hpp> <string> <vector> <map>
                              <memory> <optional> <functional> <random> <filesystem>)
  endif()
  target_precompile_headers(${target} REUSE_FROM furrow_test_pch)
endfunction()

# furrow_library(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...): one CMake library per module,
# headers in <module>/include/furrow/<module>/.
# -DFURROW_UNITY=ON compiles each library and test executable as a few unity sources (8 files
# each): `./furrow.sh` builds that way, about a fifth less time from scratch. Sources must
# therefore not define the same name twice in their anonymous namespaces within one target.
option(FURROW_UNITY "Unity build of the libraries and tests (8 sources per batch)" OFF)
function(furrow_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  furrow_target_settings(${name})
  if(FURROW_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# furrow_test(<name> SOURCES ... DEPS ... [LABEL unit|e2e] [PROCESSORS n] [ONE_PROCESS]): a GTest
# executable whose tests CTest discovers, each run in a process of its own (ONE_PROCESS: one CTest
# test runs the whole executable, for tests that share a fixture too expensive to build per
# test). Tests run from the repository root so that ../shared/data resolves as the project's docs
# say. LABEL defaults to `unit`; the sanitizer pass of `./furrow.sh test` runs the
# `unit` label, so long end-to-end tests (rendering, whole runs) are labelled `e2e`; a sanitizer
# build does not build them by default and registers none of their tests (and a build with
# FURROW_E2E_ONLY likewise skips the `unit` executables). PROCESSORS (default 1)
# is the number of threads each test of the executable keeps busy (the renderer, the ledger), so
# that `ctest -j N` never runs more threads than N.
function(furrow_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "LABEL;PROCESSORS" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  if(NOT ARG_PROCESSORS)
    set(ARG_PROCESSORS 1)
  endif()
  set(skip_build FALSE)  # built only on request, no tests registered
  if(FURROW_SANITIZE AND ARG_LABEL STREQUAL "e2e")
    set(skip_build TRUE)
  elseif(FURROW_E2E_ONLY AND NOT ARG_LABEL STREQUAL "e2e")
    set(skip_build TRUE)
  endif()
  if(skip_build)
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  else()
    add_executable(${name} ${ARG_SOURCES})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # "support/..."
  furrow_test_settings(${name})
  furrow_test_pch(${name})
  if(FURROW_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
  if(skip_build)
    return()
  endif()
  set(props LABELS ${ARG_LABEL} PROCESSORS ${ARG_PROCESSORS}
            ENVIRONMENT "FURROW_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # Under the sanitizers each process costs ~0.25 s to start and to check for leaks at exit: one
  # CTest test per executable there (the ASan unit pass of CI took 114 s instead of 171 s on 2
  # cores); the failing test's name is in the output.
  if(ARG_ONE_PROCESS OR FURROW_SANITIZE)  # or the tests share a fixture too expensive per test
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES ${props})
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                         PROPERTIES ${props})
  endif()
endfunction()

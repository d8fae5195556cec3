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
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# furrow_library(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...): one CMake library per module,
# headers in <module>/include/furrow/<module>/.
function(furrow_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  furrow_target_settings(${name})
endfunction()

# furrow_test(<name> SOURCES ... DEPS ... [LABEL unit|e2e]): a GTest executable discovered by
# CTest. Tests run from the repository root so that ../shared/data resolves as the project's docs
# say. LABEL defaults to `unit`; the sanitizer pass of `./furrow.sh test` runs the `unit` label,
# so long end-to-end tests (rendering, whole runs) are labelled `e2e`; a sanitizer build does not
# build them by default and registers none of their tests.
function(furrow_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  set(skip_e2e FALSE)
  if(FURROW_SANITIZE AND ARG_LABEL STREQUAL "e2e")
    set(skip_e2e TRUE)
  endif()
  if(skip_e2e)
    add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
  else()
    add_executable(${name} ${ARG_SOURCES})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  furrow_target_settings(${name})
  if(skip_e2e)
    return()
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS ${ARG_LABEL}
                                  ENVIRONMENT "FURROW_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

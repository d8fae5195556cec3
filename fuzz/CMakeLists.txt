# Fuzz targets, one per parser (README "Fuzzing"): fuzz/<target>.cpp defines
# LLVMFuzzerTestOneInput. With -DFURROW_FUZZ=ON (clang) each is an executable furrow_fuzz_<target>
# linked with libFuzzer (./furrow.sh fuzz builds and runs them: target furrow_fuzz_targets).
# Otherwise all are linked into one executable with our own driver replay_main.cpp (one link
# instead of one per target), and each target is a unit test: its seeds (corpus/<target>/), its
# regressions (regressions/<target>/, *.pending skipped) and 1 s of mutations (CI time).
set(FURROW_FUZZ_TARGETS
    g2o trajectory_tum trajectory_kitti trajectory_euroc times config
    vocab_text vocab_yaml vocab_binary vocab_dbow3 vocab_gzip
    calib_furrow calib_kitti calib_kitti_raw calib_euroc calib_ros image oxts)
if(FURROW_HAVE_ROSBAG)
  list(APPEND FURROW_FUZZ_TARGETS rosbag camera_info bag_check)
endif()

add_library(furrow_fuzz_support STATIC fuzz_support.cpp drive_fixture.cpp)
# datasets/src: the readers' internals the targets call (LoadCameraFile, LoadGray, bag::Decode).
target_include_directories(furrow_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/datasets/src)
target_link_libraries(furrow_fuzz_support PUBLIC furrow_core PRIVATE opencv_imgcodecs)
furrow_target_settings(furrow_fuzz_support)

# The libraries each target calls (so that a target builds without the ones it does not use).
function(furrow_fuzz_deps target)
  if(target STREQUAL "g2o")
    set(deps furrow_backend)
  elseif(target MATCHES "^vocab_")
    set(deps furrow_vocab)
  elseif(target STREQUAL "config")
    set(deps furrow_config)
  elseif(target MATCHES "^(rosbag|camera_info|bag_check)$")
    set(deps furrow_datasets furrow_calibration furrow_rosbag_deps)
  else()
    set(deps furrow_datasets furrow_calibration opencv_imgcodecs)
  endif()
  set(deps ${deps} PARENT_SCOPE)
endfunction()

if(FURROW_FUZZ)
  add_custom_target(furrow_fuzz_targets)
  foreach(target IN LISTS FURROW_FUZZ_TARGETS)
    add_executable(furrow_fuzz_${target} ${target}.cpp)
    furrow_fuzz_deps(${target})
    target_link_libraries(furrow_fuzz_${target} PRIVATE furrow_fuzz_support ${deps})
    furrow_target_settings(furrow_fuzz_${target})
    target_link_options(furrow_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(furrow_fuzz_targets furrow_fuzz_${target})
  endforeach()
  return()
endif()

if(NOT FURROW_BUILD_TESTS OR FURROW_E2E_ONLY)  # the replay tests are unit tests
  return()
endif()
# The targets are compiled in two batches, each one source that #includes its targets with
# LLVMFuzzerTestOneInput renamed to FurrowFuzz_<target> (the test build then parses the headers
# twice instead of 20 times); target sources therefore keep their anonymous names unique.
set(entries "")
set(batch_0 "")
set(batch_1 "")
set(index 0)
foreach(target IN LISTS FURROW_FUZZ_TARGETS)
  string(APPEND entries "FURROW_FUZZ_TARGET(${target})\n")
  math(EXPR batch "${index} % 2")
  string(APPEND batch_${batch} "#define LLVMFuzzerTestOneInput FurrowFuzz_${target}\n"
                               "#include \"${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp\"\n"
                               "#undef LLVMFuzzerTestOneInput\n")
  math(EXPR index "${index} + 1")
endforeach()
set(sources "")
foreach(batch 0 1)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/fuzz_batch_${batch}.cpp)
  file(WRITE ${file}.new "${batch_${batch}}")
  configure_file(${file}.new ${file} COPYONLY)  # rewritten only when it changes
  list(APPEND sources ${file})
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.inc.new "${entries}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.inc.new
               ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.inc COPYONLY)
add_executable(furrow_fuzz_replay replay_main.cpp ${sources})
target_include_directories(furrow_fuzz_replay PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(furrow_fuzz_replay PRIVATE furrow_fuzz_support furrow_datasets
                                                 furrow_calibration furrow_config furrow_backend
                                                 furrow_vocab opencv_imgcodecs)
if(FURROW_HAVE_ROSBAG)
  target_link_libraries(furrow_fuzz_replay PRIVATE furrow_rosbag_deps)
endif()
furrow_test_settings(furrow_fuzz_replay)
# Every target replays its seeds and regressions, then 1 s of mutations (CI time). The bag
# targets' findings (before the bag checker, datasets/src/bag/bag_check.cpp) pass under ASan now:
# 60 s of CameraInfo mutants (3.2 million) and 120 s of bag mutants (19841), seed 3.
foreach(target IN LISTS FURROW_FUZZ_TARGETS)
  set(seeds ${target})
  if(target STREQUAL "bag_check")  # the checker alone, on the bag reader's inputs
    set(seeds rosbag)
  endif()
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${seeds})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${seeds})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${seeds})
  endif()
  add_test(NAME fuzz_${target}
           COMMAND furrow_fuzz_replay ${target} ${inputs} --mutate-s 1 --seed 1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # A hang is a finding too: fail it in a minute rather than at CTest's 25.
  set_tests_properties(fuzz_${target} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

# The binary seeds of corpus/ (vocabularies, images, bags), written with furrow's own writers.
add_executable(furrow_fuzz_make_corpus EXCLUDE_FROM_ALL make_corpus.cpp)
target_link_libraries(furrow_fuzz_make_corpus PRIVATE furrow_vocab opencv_imgcodecs)
if(FURROW_HAVE_ROSBAG)
  target_link_libraries(furrow_fuzz_make_corpus PRIVATE furrow_bag_writer furrow_rosbag_deps)
  target_compile_definitions(furrow_fuzz_make_corpus PRIVATE FURROW_FUZZ_WITH_BAGS)
endif()
furrow_test_settings(furrow_fuzz_make_corpus)

# `furrow vocab` as a process: train on the EuRoC micro sequence (skipped when absent), then
# convert binary -> text -> binary (identical bytes) and show info; bad input exits 2.
set(VOCAB_EUROC ${SHARED_DATA}/stereo/euroc_micro_V101)
set(VOCAB_OUT ${CMAKE_CURRENT_BINARY_DIR}/vocab_out)
file(MAKE_DIRECTORY ${VOCAB_OUT})
furrow_cli_test(vocab_train 0
  ARGS vocab train ${VOCAB_EUROC} -k 4 -L 3 --max-images 20 -o ${VOCAB_OUT}/v.fvoc
  OUT "k 4, L 3, [0-9]+ words" REQUIRES ${VOCAB_EUROC} SETUP vocab_trained)
# Several inputs of every kind (a KITTI raw drive, an EuRoC folder, single image files): the
# images are shared out per input, a single image gives its one image, the largest the rest.
set(VOCAB_STEREO ${SHARED_DATA}/stereo)
furrow_cli_test(vocab_train_mixed_inputs 0
  ARGS vocab train ${VOCAB_STEREO}/kitti_raw_2011_09_26 ${VOCAB_EUROC}
       ${VOCAB_STEREO}/middlebury_aloe/aloeL.jpg ${VOCAB_STEREO}/kitti_pair/left.png
       -k 4 -L 3 --max-images 13 -o ${VOCAB_OUT}/mixed.fvoc
  OUT "kitti_raw_2011_09_26: 6 of 211 images.*euroc_micro_V101: 5 of 95 images.*aloeL.jpg: 1 of 1 images.*left.png: 1 of 1 images.*from 13 images"
  REQUIRES ${VOCAB_STEREO}/kitti_raw_2011_09_26)
furrow_cli_test(vocab_train_not_an_image 2
  ARGS vocab train ${PROJECT_SOURCE_DIR}/vocab/README.md -o ${VOCAB_OUT}/none.fvoc
  ERR "README.md" ERR_LINES 1 NO_PATH ${VOCAB_OUT}/none.fvoc)
furrow_cli_test(vocab_to_text 0 ARGS vocab convert ${VOCAB_OUT}/v.fvoc ${VOCAB_OUT}/v.txt
  REQUIRES ${VOCAB_EUROC} SETUP vocab_text NEEDS vocab_trained)
furrow_cli_test(vocab_to_binary 0 ARGS vocab convert ${VOCAB_OUT}/v.txt ${VOCAB_OUT}/v2.fvoc
  REQUIRES ${VOCAB_EUROC} SETUP vocab_binary NEEDS vocab_text)
furrow_cli_test(vocab_round_trip_identical 0 RAW
  ARGS ${CMAKE_COMMAND} -E compare_files ${VOCAB_OUT}/v.fvoc ${VOCAB_OUT}/v2.fvoc
  REQUIRES ${VOCAB_EUROC} NEEDS vocab_binary)
furrow_cli_test(vocab_info 0
  ARGS vocab info ${VOCAB_OUT}/v.fvoc --log ${VOCAB_EUROC} --max-images 10
  OUT "checksum +[0-9a-f]+.*words used" REQUIRES ${VOCAB_EUROC} NEEDS vocab_trained)
furrow_cli_test(vocab_info_missing 2 ARGS vocab info /nonexistent.fvoc
  ERR "/nonexistent.fvoc: cannot open")
furrow_cli_test(vocab_info_bad_text 2 ARGS vocab info ${PROJECT_SOURCE_DIR}/vocab/README.md --from text
  ERR "README.md:line 1: header must be 4 integers")
furrow_cli_test(vocab_bad_extension 2 ARGS vocab convert /nonexistent.fvoc ${VOCAB_OUT}/v.bin
  ERR "unknown vocabulary format")
# Numeric options are finite and in range (issue 19): one line naming the option, exit 2.
furrow_cli_test(vocab_train_zero_images 2 ARGS vocab train tests -o ${CMAKE_CURRENT_BINARY_DIR}/v0.fvoc
  --max-images 0 ERR "--max-images: must be in" ERR_LINES 1)
furrow_cli_test(vocab_train_threads_nan 2 ARGS vocab train tests -o ${CMAKE_CURRENT_BINARY_DIR}/v0.fvoc
  --threads nan ERR "--threads: must be a finite number" ERR_LINES 1)

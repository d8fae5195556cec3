# `furrow bag` on damaged ROS1 bags (issue 19): exactly one stderr line naming the file and the
# byte, exit 2, nothing written. The bags come from furrow_make_damaged_bag: the magic line then
# random bytes, and the evo example bag with bytes inverted in a chunk's header, a message
# record's header inside a chunk and an index entry (offsets from the bag's own layout).
if(NOT FURROW_HAVE_ROSBAG)
  return()
endif()
set(EVO_BAG ${SHARED_DATA}/rosbag/evo_ROS_example.bag)
set(DAMAGED ${CMAKE_CURRENT_BINARY_DIR}/bag_damaged)
file(MAKE_DIRECTORY ${DAMAGED})
add_executable(furrow_make_damaged_bag make_damaged_bag.cpp)
furrow_test_settings(furrow_make_damaged_bag)

add_test(NAME cli.bag_make_random COMMAND furrow_make_damaged_bag random ${DAMAGED}/random.bag 5000 19)
# 4118: the header length of the first chunk (at byte 4117); 4167: that of the first record
# inside it; 790766: the offset of the first entry of the index data record at byte 790703.
foreach(spec "chunk_header|4118" "message_header|4167" "index_entry|790766")
  string(REPLACE "|" ";" spec "${spec}")
  list(GET spec 0 name)
  list(GET spec 1 offset)
  add_test(NAME cli.bag_make_${name}
    COMMAND furrow_make_damaged_bag flip ${EVO_BAG} ${DAMAGED}/${name}.bag ${offset})
  set_tests_properties(cli.bag_make_${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
set_tests_properties(cli.bag_make_random cli.bag_make_chunk_header cli.bag_make_message_header
                     cli.bag_make_index_entry PROPERTIES LABELS unit FIXTURES_SETUP bag_damaged)

furrow_cli_test(bag_info_random_bytes 2 ARGS bag info ${DAMAGED}/random.bag
  ERR "random.bag:byte 13: " ERR_LINES 1 NEEDS bag_damaged)
furrow_cli_test(bag_trajectory_random_bytes 2
  ARGS bag trajectory ${DAMAGED}/random.bag --topic groundtruth -o ${DAMAGED}/random.tum
  ERR "random.bag:byte 13: " ERR_LINES 1 NO_PATH ${DAMAGED}/random.tum NEEDS bag_damaged)
furrow_cli_test(bag_info_damaged_chunk_header 2 ARGS bag info ${DAMAGED}/chunk_header.bag
  ERR "chunk_header.bag:byte 4117: " ERR_LINES 1 REQUIRES ${EVO_BAG} NEEDS bag_damaged)
furrow_cli_test(bag_trajectory_damaged_chunk_header 2
  ARGS bag trajectory ${DAMAGED}/chunk_header.bag --topic groundtruth -o ${DAMAGED}/chunk.tum
  ERR "chunk_header.bag:byte 4117: " ERR_LINES 1 NO_PATH ${DAMAGED}/chunk.tum
  REQUIRES ${EVO_BAG} NEEDS bag_damaged)
furrow_cli_test(bag_trajectory_damaged_message_header 2
  ARGS bag trajectory ${DAMAGED}/message_header.bag --topic groundtruth -o ${DAMAGED}/message.tum
  ERR "message_header.bag:byte 4166: in a chunk: " ERR_LINES 1
  NO_PATH ${DAMAGED}/message.tum REQUIRES ${EVO_BAG} NEEDS bag_damaged)
furrow_cli_test(bag_info_damaged_index_entry 2 ARGS bag info ${DAMAGED}/index_entry.bag
  ERR "index_entry.bag:byte 790703: index entry 0 points at offset" ERR_LINES 1
  REQUIRES ${EVO_BAG} NEEDS bag_damaged)
furrow_cli_test(run_damaged_bag 2
  ARGS run ${DAMAGED}/index_entry.bag --left /l --right /r -o ${DAMAGED}/run
  ERR "index_entry.bag:byte 790703: " ERR_LINES 1 NO_PATH ${DAMAGED}/run
  REQUIRES ${EVO_BAG} NEEDS bag_damaged)

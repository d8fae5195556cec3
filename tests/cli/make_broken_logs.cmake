# Two broken copies of a small furrow log, for `furrow run` bad-input tests:
#   cmake -DSRC=log -DNO_IMAGES=dir -DCORRUPT=dir -P make_broken_logs.cmake
# NO_IMAGES: the log's times.txt and calib.yaml with empty left/ and right/ folders.
# CORRUPT: the whole log with left/000005.png overwritten by bytes that are not an image.
file(REMOVE_RECURSE "${NO_IMAGES}" "${CORRUPT}")
file(MAKE_DIRECTORY "${NO_IMAGES}/left" "${NO_IMAGES}/right")
file(COPY "${SRC}/times.txt" "${SRC}/calib.yaml" DESTINATION "${NO_IMAGES}")
file(COPY "${SRC}/" DESTINATION "${CORRUPT}")
file(WRITE "${CORRUPT}/left/000005.png" "this is not a PNG image\n")

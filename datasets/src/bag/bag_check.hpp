// The gate between a ROS1 bag file and rosbag_storage, which crashes on damaged input: CheckBag
// walks the whole file before anything else reads it (the magic line, every record's lengths and
// fields, every chunk decompressed and its records walked, every index entry against the message
// it points at, the index against the chunks). Input: a path. Output: the complete chunks in file
// order and whether rosbag_storage may open the file (closed, index consistent), or, for a bag cut
// short or never closed, where it ends: those are read by furrow's own chunk scan. Any other
// damage is an InputError naming the file, the byte offset and the problem.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace furrow::datasets::bag {

/// A complete chunk record whose data decompress to its declared size and hold whole records.
struct Chunk {
  std::uint64_t pos = 0;      ///< the record's first byte in the file
  std::uint64_t data_at = 0;  ///< its data's first byte
  std::uint32_t data_len = 0;
  std::uint32_t size = 0;   ///< bytes once decompressed
  std::string compression;  ///< none, bz2 or lz4
};

struct Layout {
  std::string path;
  std::uint64_t file_size = 0;
  std::vector<Chunk> chunks;  ///< every complete chunk, in file order
  /// Closed, with an index consistent with the chunks: rosbag_storage may read it.
  bool indexed = false;
  /// When not indexed: why the index is unusable, and where the readable part ends.
  std::string index_problem, cut;
};

/// Checks `path` whole (see above); InputError "PATH:byte N: problem" on damage that is not a cut.
std::shared_ptr<const Layout> CheckBag(const std::string& path);

}  // namespace furrow::datasets::bag

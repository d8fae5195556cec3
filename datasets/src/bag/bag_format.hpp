// The bytes of a ROS1 bag v2.0 (the rosbag wiki's "Bags/Format/2.0"), without ROS: the magic line,
// then records <u32 header_len><header><u32 data_len><data>; a header is fields
// <u32 len><name>=<value>, one of them `op` (one byte). Little-endian, like every host furrow
// runs on. Used by the checker (bag_check.hpp) and the chunk scan (bag_stream.cpp).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace furrow::datasets::bag {

inline constexpr char kMagic[] = "#ROSBAG V2.0\n";
inline constexpr std::size_t kMagicLength = sizeof(kMagic) - 1;

inline constexpr std::uint8_t kOpMessage = 0x02, kOpBagHeader = 0x03, kOpIndex = 0x04,
                              kOpChunk = 0x05, kOpChunkInfo = 0x06, kOpConnection = 0x07;

/// Record headers hold a few short fields (op, conn, topic, time, ...): a larger one is damage.
inline constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;
/// A chunk holds a few MB (rosbag closes one at 768 KB, or after one larger message): a declared
/// uncompressed size above this is damage.
inline constexpr std::uint32_t kMaxChunkBytes = 1u << 30;

inline std::uint32_t ReadU32(const char* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
inline std::uint64_t ReadU64(const char* p) {
  std::uint64_t v = 0;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

/// `text` fit for an error line: at most 40 characters, anything unprintable as \xNN.
std::string Printable(std::string_view text);

/// The fields of one record header, as views into it.
class Fields {
 public:
  /// Parses `n` bytes at `p`; false (with why()) when the fields do not fill them exactly.
  bool Parse(const char* p, std::size_t n);
  /// The value of `name`, or nullptr.
  const std::string_view* Find(std::string_view name) const;
  /// The op byte, or -1 when `op` is missing or not one byte.
  int Op() const;
  const std::string& why() const { return why_; }

 private:
  std::vector<std::pair<std::string_view, std::string_view>> fields_;
  std::string why_;
};

/// One record in a buffer: where its header and data are.
struct RecordView {
  std::size_t header_at = 0, data_at = 0, end = 0;  ///< offsets in the buffer
  std::uint32_t header_len = 0, data_len = 0;
};

/// The record at `at` in the `n` bytes of `p`; false (with *why) when it does not fit in them.
bool RecordAt(const char* p, std::size_t n, std::size_t at, RecordView* r, std::string* why);

/// Decompresses a chunk's data into `out` (exactly `size` bytes); false (with *why) when the
/// compression is unknown or the data do not decompress to that size. Allocates no more than the
/// data decompress to (bz2) or a bound of their size (lz4).
bool DecompressChunk(const std::string& compression, const char* data, std::size_t n,
                     std::uint32_t size, std::vector<char>* out, std::string* why);

}  // namespace furrow::datasets::bag

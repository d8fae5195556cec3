// The bytes of ROS1 bags in tests, written from the format (the rosbag wiki's "Bags/Format/2.0")
// apart from furrow's reader: records found by a plain walk, so tests can damage one on purpose.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace furrow::datasets::testing {

inline std::string Slurp(const std::filesystem::path& path) {
  std::string bytes(std::filesystem::file_size(path), '\0');
  std::ifstream(path, std::ios::binary)
      .read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

inline void Spit(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::uint32_t U32At(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
inline void PutU32(std::string* b, std::size_t at, std::uint32_t v) {
  std::memcpy(b->data() + at, &v, 4);
}
inline void PutU64(std::string* b, std::size_t at, std::uint64_t v) {
  std::memcpy(b->data() + at, &v, 8);
}

/// A record of a valid bag: where it and its parts are; `values` the offset of each field's value.
struct BagRecord {
  std::size_t pos = 0, header_len = 0, data_at = 0, data_len = 0;
  int op = -1;
  std::map<std::string, std::size_t> values;
};

/// The records of bytes [from, to) of a valid bag: its top level (from 13), or an uncompressed
/// chunk's data.
inline std::vector<BagRecord> BagRecords(const std::string& b, std::size_t from, std::size_t to) {
  std::vector<BagRecord> out;
  for (std::size_t at = from; at < to;) {
    BagRecord r;
    r.pos = at;
    r.header_len = U32At(b, at);
    for (std::size_t f = at + 4; f < at + 4 + r.header_len;) {
      const std::uint32_t len = U32At(b, f);
      const std::string field = b.substr(f + 4, len);
      const std::size_t eq = field.find('=');
      r.values[field.substr(0, eq)] = f + 4 + eq + 1;
      if (field.substr(0, eq) == "op") r.op = static_cast<std::uint8_t>(field[eq + 1]);
      f += 4 + len;
    }
    r.data_len = U32At(b, at + 4 + r.header_len);
    r.data_at = at + 8 + r.header_len;
    out.push_back(r);
    at = r.data_at + r.data_len;
  }
  return out;
}

inline const BagRecord& FirstRecord(const std::vector<BagRecord>& records, int op) {
  for (const BagRecord& r : records) {
    if (r.op == op) return r;
  }
  throw std::runtime_error("no record of op " + std::to_string(op));
}

}  // namespace furrow::datasets::testing

// CheckBag (bag_check.hpp). A closed bag is: the magic line; the bag header (op 0x03: index_pos,
// conn_count, chunk_count; padded); chunks (op 0x05: compression, size; data: connection records
// op 0x07 and message data records op 0x02), each followed by one index data record (op 0x04: ver,
// conn, count; data count x {time, offset}) per connection it holds; then, at index_pos,
// conn_count connection records and chunk_count chunk info records (op 0x06: ver, chunk_pos,
// start_time, end_time, count; data count x {conn, count}). A recording never closed has
// index_pos 0 and no index; one cut short ends inside a record. Every loop below advances through
// bytes of the file or of a chunk, so a damaged count cannot make it run longer than the file.
#include "bag_check.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "bag_format.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::bag {
namespace {

/// Connection data (topic, type, md5sum, message_definition, ...) run to a few KB.
constexpr std::uint32_t kMaxConnectionBytes = 1u << 24;

std::string Hex(int op) {
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02x", op);
  return text;
}

/// A top-level record: where it is and its header.
struct FileRecord {
  std::uint64_t pos = 0, data_at = 0, end = 0;
  std::uint32_t data_len = 0;
  int op = -1;
};

class BagChecker {
 public:
  explicit BagChecker(const std::string& path) : in_(path, std::ios::binary) {
    layout_.path = path;
  }

  Layout Run() {
    RequireMagic();
    BagHeader();
    closed_ = index_pos_ != 0 && index_pos_ < layout_.file_size;
    while (at_ < layout_.file_size) {
      if (closed_ && !in_index_ && at_ > index_pos_) {
        Fail(index_pos_, "the bag header's index_pos " + std::to_string(index_pos_) +
                             " is not at a record boundary");
      }
      in_index_ = in_index_ || (closed_ && at_ == index_pos_);
      FileRecord r;
      if (!Frame(&r) || !Record(r)) return Cut();
      at_ = r.end;
    }
    if (!closed_) {
      return CutAt("the file ends at byte " + std::to_string(at_) +
                   " where its index should follow");
    }
    if (index_records_ < std::uint64_t{conn_count_} + chunk_count_) {
      return CutAt("the index ends at byte " + std::to_string(at_) + " after " +
                   std::to_string(index_records_) + " of its " +
                   std::to_string(std::uint64_t{conn_count_} + chunk_count_) + " records");
    }
    CheckConnectionIds();
    layout_.indexed = true;
    return std::move(layout_);
  }

 private:
  [[noreturn]] void Fail(std::uint64_t at, const std::string& why) const {
    throw InputError(layout_.path, "byte " + std::to_string(at), why);
  }

  void Read(std::uint64_t at, std::size_t n, char* out) {
    in_.seekg(static_cast<std::streamoff>(at));
    if (!in_.read(out, static_cast<std::streamsize>(n))) Fail(at, "unreadable");
  }

  void RequireMagic() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(layout_.path, ec)) {
      throw InputError(
          layout_.path, "",
          std::filesystem::exists(layout_.path, ec) ? "not a regular file" : "no such file");
    }
    layout_.file_size = std::filesystem::file_size(layout_.path, ec);
    std::string head(kMagicLength, '\0');
    in_.read(head.data(), static_cast<std::streamsize>(kMagicLength));
    if (!in_ || head.rfind("#ROSBAG V", 0) != 0) {
      throw InputError(layout_.path, "", "not a ROS bag (it does not start with \"#ROSBAG V\")");
    }
    if (head != kMagic) {
      throw InputError(
          layout_.path, "",
          "bag format " + Printable(head.substr(9, 3)) + " is not supported (only 2.0)");
    }
    at_ = kMagicLength;
  }

  /// Reads the lengths and header of the record at at_; false when it runs past the end of the
  /// file where a cut is possible (a recording never closed, or inside the index).
  bool Frame(FileRecord* r) {
    const std::uint64_t size = layout_.file_size;
    r->pos = at_;
    std::uint32_t header_len = 0;
    char len4[4];
    if (size - at_ >= 4) {
      Read(at_, 4, len4);
      header_len = ReadU32(len4);
      if (header_len > kMaxHeaderBytes) {
        Fail(at_, "record header length " + std::to_string(header_len) + " is over the " +
                      std::to_string(kMaxHeaderBytes) + "-byte cap");
      }
    }
    if (size - at_ < 8 || header_len > size - at_ - 8) {
      return CutPossible(*r, "its header length runs past the end of the file");
    }
    header_.resize(header_len);
    Read(at_ + 4, header_len, header_.data());
    Read(at_ + 4 + header_len, 4, len4);
    r->data_len = ReadU32(len4);
    r->data_at = at_ + 8 + header_len;
    if (r->data_len > size - r->data_at) {
      return CutPossible(
          *r, "its data length " + std::to_string(r->data_len) + " runs past the end of the file");
    }
    r->end = r->data_at + r->data_len;
    if (!fields_.Parse(header_.data(), header_.size())) Fail(r->pos, fields_.why());
    r->op = fields_.Op();
    if (r->op < 0) Fail(r->pos, "record header without a one-byte op field");
    return true;
  }

  bool CutPossible(const FileRecord& r, const std::string& why) {
    const std::string file = ", " + std::to_string(layout_.file_size) + " bytes";
    if (closed_ && !in_index_) {
      Fail(r.pos,
           "record: " + why + file + ", before the index at byte " + std::to_string(index_pos_));
    }
    cut_ = "truncated record at byte " + std::to_string(r.pos) + " (" + why + file + ")";
    return false;
  }

  Layout Cut() { return CutAt(cut_); }

  Layout CutAt(const std::string& where) {
    layout_.cut = where;
    layout_.index_problem =
        index_pos_ == 0 ? "the bag header's index_pos is 0: the recording was not closed"
        : !closed_      ? "its index, at byte " + std::to_string(index_pos_) +
                         ", lies beyond the end of the file"
                   : "its index, at byte " + std::to_string(index_pos_) + ", is incomplete";
    return std::move(layout_);
  }

  /// Checks one complete top-level record; false when it ends the readable part (an unfinished
  /// chunk of a recording never closed).
  bool Record(const FileRecord& r) {
    if (in_index_) {
      IndexRecord(r);
      return true;
    }
    switch (r.op) {
      case kOpChunk:
        return ChunkRecord(r);
      case kOpIndex:
        IndexData(r);
        return true;
      case kOpConnection:
        ReadData(r, kMaxConnectionBytes);
        Connection(data_.data(), data_.size(), r.pos, nullptr);
        return true;
      case kOpMessage:
        Fail(r.pos, "a message data record outside a chunk");
      case kOpBagHeader:
        Fail(r.pos, "a second bag header");
      case kOpChunkInfo:
        Fail(r.pos, "a chunk info record outside the index (the bag header's index_pos is " +
                        std::to_string(index_pos_) + ")");
      default:
        Fail(r.pos, "unknown record op " + Hex(r.op));
    }
  }

  void BagHeader() {
    FileRecord r;
    if (layout_.file_size - at_ < 8 || !Frame(&r)) {
      Fail(kMagicLength, "the file ends inside the bag header record");
    }
    if (r.op != kOpBagHeader) {
      Fail(r.pos, "the first record is op " + Hex(r.op) + ", not the bag header (0x03)");
    }
    index_pos_ = U64("index_pos", r.pos);
    conn_count_ = U32("conn_count", r.pos);
    chunk_count_ = U32("chunk_count", r.pos);
    at_ = r.end;
  }

  std::string_view Field(const char* name, std::size_t bytes, std::uint64_t at) const {
    const std::string_view* v = fields_.Find(name);
    if (v == nullptr) Fail(at, std::string("record header without the field ") + name);
    if (bytes > 0 && v->size() != bytes) {
      Fail(at, std::string("field ") + name + " has " + std::to_string(v->size()) +
                   " bytes, expected " + std::to_string(bytes));
    }
    return *v;
  }
  std::uint32_t U32(const char* name, std::uint64_t at) const {
    return ReadU32(Field(name, 4, at).data());
  }
  std::uint64_t U64(const char* name, std::uint64_t at) const {
    return ReadU64(Field(name, 8, at).data());
  }

  /// A time (u32 sec, u32 nsec) that ros::Time accepts: it throws on a second or more of nsec.
  static bool TimeOk(const char* p) { return ReadU32(p + 4) < 1000000000u; }
  void TimeField(const char* name, std::uint64_t at) const {
    if (!TimeOk(Field(name, 8, at).data())) {
      Fail(at, std::string("field ") + name + " holds a second or more of nanoseconds");
    }
  }

  void ReadData(const FileRecord& r, std::uint64_t cap) {
    if (r.data_len > cap) {
      Fail(r.pos, "data length " + std::to_string(r.data_len) + " is over the " +
                      std::to_string(cap) + "-byte cap for op " + Hex(r.op));
    }
    data_.resize(r.data_len);
    Read(r.data_at, r.data_len, data_.data());
  }

  /// Connection data (fields topic, type, md5sum, ...) with the header in fields_; records the id
  /// in `ids` too when given.
  void Connection(const char* data, std::size_t n, std::uint64_t at, std::set<std::uint32_t>* ids) {
    const std::uint32_t conn = U32("conn", at);
    Field("topic", 0, at);
    Fields c;
    if (!c.Parse(data, n)) Fail(at, "connection data: " + c.why());
    if (c.Find("type") == nullptr || c.Find("md5sum") == nullptr) {
      Fail(at, "connection data without type or md5sum");
    }
    connections_.insert(conn);
    if (ids != nullptr) ids->insert(conn);
  }

  bool ChunkRecord(const FileRecord& r);
  void ChunkRecords(const Chunk& chunk);
  void IndexData(const FileRecord& r);
  void IndexRecord(const FileRecord& r);
  void CheckConnectionIds() const;

  std::ifstream in_;
  Layout layout_;
  std::uint64_t at_ = 0, index_pos_ = 0;
  std::uint32_t conn_count_ = 0, chunk_count_ = 0;
  bool closed_ = false, in_index_ = false;
  std::string cut_;
  std::vector<char> header_, data_, chunk_;
  Fields fields_;
  /// The messages of the last chunk (offset in it, connection), for its index data records.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> messages_;
  std::map<std::uint64_t, std::uint32_t> index_records_after_;  ///< chunk pos -> index records
  std::set<std::uint32_t> connections_, index_connections_, message_conns_, index_conns_;
  std::uint64_t index_records_ = 0;
};

bool BagChecker::ChunkRecord(const FileRecord& r) {
  const std::string compression(Field("compression", 0, r.pos));
  const std::uint32_t size = U32("size", r.pos);
  if (r.data_len == 0 && !closed_) {
    cut_ =
        "an unfinished chunk at byte " + std::to_string(r.pos) + " (the recording was not closed)";
    return false;
  }
  ReadData(r, kMaxChunkBytes);
  std::string why;
  if (!DecompressChunk(compression, data_.data(), data_.size(), size, &chunk_, &why)) {
    Fail(r.pos, "chunk: " + why);
  }
  Chunk c{r.pos, r.data_at, r.data_len, size, compression};
  ChunkRecords(c);
  index_records_after_[r.pos] = 0;
  layout_.chunks.push_back(std::move(c));
  return true;
}

/// The records inside a decompressed chunk: message data and connections only.
void BagChecker::ChunkRecords(const Chunk& chunk) {
  messages_.clear();
  const auto fail = [&](std::size_t at, const std::string& why) {
    if (chunk.compression == "none") Fail(chunk.data_at + at, "in a chunk: " + why);
    Fail(chunk.pos, "in the chunk's " + chunk.compression + " data, at offset " +
                        std::to_string(at) + ": " + why);
  };
  RecordView r;
  std::string why;
  for (std::size_t at = 0; at < chunk_.size(); at = r.end) {
    if (!RecordAt(chunk_.data(), chunk_.size(), at, &r, &why)) fail(at, "record " + why);
    if (!fields_.Parse(chunk_.data() + r.header_at, r.header_len)) fail(at, fields_.why());
    const int op = fields_.Op();
    const std::uint64_t where = chunk.compression == "none" ? chunk.data_at + at : chunk.pos;
    if (op == kOpMessage) {
      const std::uint32_t conn = U32("conn", where);
      TimeField("time", where);
      messages_.emplace_back(static_cast<std::uint32_t>(at), conn);
      message_conns_.insert(conn);
    } else if (op == kOpConnection) {
      Connection(chunk_.data() + r.data_at, r.data_len, where, nullptr);
    } else {
      fail(at, op < 0 ? "record header without a one-byte op field"
                      : "op " + Hex(op) + " (only messages and connections belong in a chunk)");
    }
  }
}

/// Index data after a chunk: every entry the offset of a message of its connection in the chunk.
void BagChecker::IndexData(const FileRecord& r) {
  if (layout_.chunks.empty()) Fail(r.pos, "an index data record before any chunk");
  if (U32("ver", r.pos) != 1) Fail(r.pos, "index data version is not 1");
  const std::uint32_t conn = U32("conn", r.pos), count = U32("count", r.pos);
  if (std::uint64_t{count} * 12 != r.data_len) {
    Fail(r.pos, "index data of " + std::to_string(count) + " entries hold " +
                    std::to_string(r.data_len) + " bytes, expected 12 each");
  }
  if (count > messages_.size()) {  // before reading: the data are read whole
    Fail(r.pos, "index data of " + std::to_string(count) + " entries for a chunk of " +
                    std::to_string(messages_.size()) + " messages");
  }
  ReadData(r, r.data_len);
  for (std::uint32_t i = 0; i < count; ++i) {
    const char* entry = data_.data() + 12 * std::size_t{i};
    if (!TimeOk(entry)) {
      Fail(r.pos, "index entry " + std::to_string(i) + " holds a second or more of nanoseconds");
    }
    const std::uint32_t offset = ReadU32(entry + 8);
    const auto it = std::lower_bound(messages_.begin(), messages_.end(),
                                     std::make_pair(offset, std::uint32_t{0}));
    if (it == messages_.end() || it->first != offset || it->second != conn) {
      Fail(r.pos, "index entry " + std::to_string(i) + " points at offset " +
                      std::to_string(offset) + ", not at a message of connection " +
                      std::to_string(conn) + " in the chunk at byte " +
                      std::to_string(layout_.chunks.back().pos));
    }
  }
  index_conns_.insert(conn);
  ++index_records_after_[layout_.chunks.back().pos];
}

/// At index_pos: conn_count connections, then chunk_count chunk infos.
void BagChecker::IndexRecord(const FileRecord& r) {
  const std::uint64_t k = index_records_++;
  if (k < conn_count_) {
    if (r.op != kOpConnection) {
      Fail(r.pos, "index record " + std::to_string(k) + " is op " + Hex(r.op) +
                      ", expected a connection (0x07): the bag header says " +
                      std::to_string(conn_count_));
    }
    ReadData(r, kMaxConnectionBytes);
    Connection(data_.data(), data_.size(), r.pos, &index_connections_);
    return;
  }
  if (k >= std::uint64_t{conn_count_} + chunk_count_ || r.op != kOpChunkInfo) {
    Fail(r.pos, "index record " + std::to_string(k) + " is op " + Hex(r.op) + ": the bag header " +
                    "says " + std::to_string(conn_count_) + " connections and " +
                    std::to_string(chunk_count_) + " chunk infos");
  }
  if (U32("ver", r.pos) != 1) Fail(r.pos, "chunk info version is not 1");
  const std::uint64_t chunk_pos = U64("chunk_pos", r.pos);
  TimeField("start_time", r.pos);
  TimeField("end_time", r.pos);
  const std::uint32_t count = U32("count", r.pos);
  if (std::uint64_t{count} * 8 != r.data_len) {
    Fail(r.pos, "chunk info of " + std::to_string(count) + " connections holds " +
                    std::to_string(r.data_len) + " bytes, expected 8 each");
  }
  const auto chunk = index_records_after_.find(chunk_pos);
  if (chunk == index_records_after_.end()) {
    Fail(r.pos, "chunk info's chunk_pos " + std::to_string(chunk_pos) + " is not a chunk");
  }
  if (chunk->second != count) {
    Fail(r.pos, "chunk info says " + std::to_string(count) + " connections, the chunk at byte " +
                    std::to_string(chunk_pos) + " is followed by " + std::to_string(chunk->second) +
                    " index records");
  }
  ReadData(r, r.data_len);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::uint32_t conn = ReadU32(data_.data() + 8 * std::size_t{i});
    if (index_connections_.count(conn) == 0) {
      Fail(r.pos, "chunk info names connection " + std::to_string(conn) + ", not in the index");
    }
  }
}

void BagChecker::CheckConnectionIds() const {
  for (const std::uint32_t conn : index_conns_) {
    if (index_connections_.count(conn) == 0) {
      Fail(index_pos_,
           "index data of connection " + std::to_string(conn) + " that the index does not define");
    }
  }
  for (const std::uint32_t conn : message_conns_) {
    if (connections_.count(conn) == 0) {
      Fail(index_pos_,
           "messages of connection " + std::to_string(conn) + " that no record defines");
    }
  }
}

}  // namespace

std::shared_ptr<const Layout> CheckBag(const std::string& path) {
  return std::make_shared<const Layout>(BagChecker(path).Run());
}

}  // namespace furrow::datasets::bag

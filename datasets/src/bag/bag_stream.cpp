// MessageStream: rosbag::View when the index is usable, else a sequential chunk scan.
// Bag format 2.0 (the rosbag wiki's "Bags/Format/2.0"): after the magic line, records of
// <u32 header_len><header: fields u32 len + "name=value"><u32 data_len><data>. Chunk records
// (op 0x05, fields compression and size) hold connection records (op 0x07) and message data
// records (op 0x02, fields conn and time); the index (connections, chunk infos) is written at
// the end of the file on close, so a cut file has none.
#include "bag_stream.hpp"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/query.h>
#include <rosbag/view.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace furrow::datasets::bag {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLength = sizeof(kMagic) - 1;
constexpr std::uint8_t kOpMessage = 0x02, kOpChunk = 0x05, kOpConnection = 0x07;
/// Larger header or chunk sizes than this are damage, not data.
constexpr std::uint64_t kMaxHeaderBytes = 1u << 24, kMaxChunkBytes = 1ull << 32;

void RequireBagFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, "",
                     std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  std::ifstream in(path, std::ios::binary);
  std::string head(kMagicLength, '\0');
  in.read(head.data(), static_cast<std::streamsize>(kMagicLength));
  if (!in || head.rfind("#ROSBAG V", 0) != 0) {
    throw InputError(path, "", "not a ROS bag (it does not start with \"#ROSBAG V\")");
  }
  if (head != kMagic) {
    throw InputError(path, "", "bag format " + head.substr(9, 3) + " is not supported (only 2.0)");
  }
}

std::uint32_t ReadU32(const char* p) {
  std::uint32_t v = 0;
  std::memcpy(&v, p, sizeof(v));  // bags are little-endian, like every host furrow runs on
  return v;
}

/// The fields of a record header; false when they do not fill it exactly.
bool ParseFields(const char* p, std::size_t n, std::map<std::string, std::string>* fields) {
  fields->clear();
  std::size_t at = 0;
  while (at < n) {
    if (n - at < 4) return false;
    const std::uint32_t len = ReadU32(p + at);
    at += 4;
    if (len > n - at) return false;
    const char* f = p + at;
    const char* eq = static_cast<const char*>(std::memchr(f, '=', len));
    if (eq == nullptr) return false;
    (*fields)[std::string(f, eq)] = std::string(eq + 1, f + len);
    at += len;
  }
  return true;
}

std::uint32_t FieldU32(const std::map<std::string, std::string>& fields, const char* name) {
  const auto it = fields.find(name);
  return it == fields.end() || it->second.size() < 4 ? 0 : ReadU32(it->second.data());
}

int FieldOp(const std::map<std::string, std::string>& fields) {
  const auto it = fields.find("op");
  return it == fields.end() || it->second.size() != 1 ? -1
                                                      : static_cast<std::uint8_t>(it->second[0]);
}

std::string Offset(std::uintmax_t at) {
  return "byte " + std::to_string(at);
}

}  // namespace

double StampSeconds(std::uint32_t sec, std::uint32_t nsec) {
  char text[32];
  std::snprintf(text, sizeof(text), "%u.%09u", sec, nsec);
  return std::strtod(text, nullptr);
}

struct MessageStream::Impl {
  std::string path;
  std::vector<std::string> warnings;
  virtual ~Impl() = default;
  virtual bool Next(Message* out) = 0;
  virtual bool indexed() const = 0;
};

namespace {

/// Through rosbag_storage's index, in record-time order.
class IndexedImpl : public MessageStream::Impl {
 public:
  IndexedImpl(const std::string& file, const std::vector<std::string>& topics) {
    path = file;
    bag_.open(file, rosbag::bagmode::Read);  // throws on a missing or damaged index
    view_ = topics.empty() ? std::make_unique<rosbag::View>(bag_)
                           : std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery(topics));
    it_ = view_->begin();
  }
  bool indexed() const override { return true; }
  bool Next(Message* out) override {
    if (done_) return false;
    try {
      if (advance_) ++it_;
      advance_ = true;
      if (it_ == view_->end()) {
        done_ = true;
        return false;
      }
      const rosbag::MessageInstance& m = *it_;
      topic_ = m.getTopic();
      type_ = m.getDataType();
      md5_ = m.getMD5Sum();
      buffer_.resize(m.size());
      ros::serialization::OStream s(buffer_.data(), static_cast<std::uint32_t>(buffer_.size()));
      m.write(s);
      out->record_ns = static_cast<std::int64_t>(m.getTime().toNSec());
    } catch (const std::exception& e) {  // rosbag::BagException on a damaged chunk
      done_ = true;
      warnings.push_back("damaged data after record time " + std::to_string(last_s_) + " s (" +
                         e.what() + "); read up to there");
      return false;
    }
    out->topic = &topic_;
    out->type = &type_;
    out->md5 = &md5_;
    out->data = buffer_.data();
    out->size = static_cast<std::uint32_t>(buffer_.size());
    last_s_ = static_cast<double>(out->record_ns) * 1e-9;
    return true;
  }

 private:
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  bool advance_ = false, done_ = false;
  std::string topic_, type_, md5_;
  std::vector<std::uint8_t> buffer_;
  double last_s_ = 0.0;
};

/// Without the index: chunk after chunk in file order, up to the first incomplete record.
class ScanImpl : public MessageStream::Impl {
 public:
  ScanImpl(const std::string& file, const std::vector<std::string>& topics)
      : in_(file, std::ios::binary), topics_(topics.begin(), topics.end()) {
    path = file;
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
    in_.seekg(static_cast<std::streamoff>(kMagicLength));
    at_ = kMagicLength;
  }
  bool indexed() const override { return false; }

  bool Next(Message* out) override {
    while (!done_) {
      if (pos_ < chunk_.size()) {
        if (InnerRecord(out)) return true;
        continue;
      }
      if (!NextChunk()) done_ = true;
    }
    return false;
  }

  std::size_t chunks() const { return chunks_; }

 private:
  struct Connection {
    std::string topic, type, md5;
    bool wanted = false;
  };

  void Damage(const std::string& what) {
    warnings.push_back(what + "; read " + std::to_string(chunks_) + " complete chunk(s) before it");
  }

  /// Reads the next top-level record; loads it when it is a chunk. False at the end or damage.
  bool NextChunk() {
    for (;;) {
      if (at_ == size_) {  // the end at a record boundary, but the index is missing
        Damage("the file ends at " + Offset(at_) + " where its index should follow");
        return false;
      }
      const std::uintmax_t start = at_;
      char len4[4];
      if (size_ - at_ < 4 || !in_.read(len4, 4)) {
        Damage("truncated record at " + Offset(start));
        return false;
      }
      const std::uint32_t header_len = ReadU32(len4);
      if (header_len > kMaxHeaderBytes || header_len > size_ - at_ - 4) {
        Damage("truncated or corrupt record header at " + Offset(start));
        return false;
      }
      header_.resize(header_len);
      in_.read(header_.data(), header_len);
      char data4[4];
      if (!in_ || size_ - at_ - 4 - header_len < 4 || !in_.read(data4, 4)) {
        Damage("truncated record at " + Offset(start));
        return false;
      }
      const std::uint32_t data_len = ReadU32(data4);
      at_ += 8 + static_cast<std::uintmax_t>(header_len);
      if (!ParseFields(header_.data(), header_.size(), &fields_)) {
        Damage("corrupt record header at " + Offset(start));
        return false;
      }
      if (data_len > size_ - at_) {
        Damage("truncated record at " + Offset(start) + " (" + std::to_string(data_len) +
               " bytes of data, " + std::to_string(size_ - at_) + " left in the file)");
        return false;
      }
      const int op = FieldOp(fields_);
      if (op != kOpChunk) {  // bag header, index data, the end's connections and chunk infos
        in_.seekg(data_len, std::ios::cur);
        at_ += data_len;
        continue;
      }
      if (data_len == 0) {
        Damage("an unfinished chunk at " + Offset(start) + " (the recording was not closed)");
        return false;
      }
      raw_.resize(data_len);
      if (!in_.read(raw_.data(), data_len)) {
        Damage("unreadable chunk at " + Offset(start));
        return false;
      }
      at_ += data_len;
      return Decompress(start);
    }
  }

  bool Decompress(std::uintmax_t start) {
    const std::string compression = fields_.count("compression") ? fields_["compression"] : "";
    const std::uint32_t size = FieldU32(fields_, "size");
    if (size > kMaxChunkBytes) {
      Damage("corrupt chunk header at " + Offset(start));
      return false;
    }
    chunk_.resize(size);
    pos_ = 0;
    bool ok = false;
    if (compression == "none") {
      ok = raw_.size() == size;
      if (ok) std::memcpy(chunk_.data(), raw_.data(), size);
    } else if (compression == "lz4") {
      unsigned int out_size = size;
      ok = roslz4_buffToBuffDecompress(raw_.data(), static_cast<unsigned int>(raw_.size()),
                                       chunk_.data(), &out_size) == ROSLZ4_OK &&
           out_size == size;
    } else if (compression == "bz2") {
      unsigned int out_size = size;
      ok = BZ2_bzBuffToBuffDecompress(chunk_.data(), &out_size, raw_.data(),
                                      static_cast<unsigned int>(raw_.size()), 0, 0) == BZ_OK &&
           out_size == size;
    } else {
      Damage("chunk at " + Offset(start) + " has unknown compression '" + compression + "'");
      chunk_.clear();
      return false;
    }
    if (!ok) {
      Damage("chunk at " + Offset(start) + " does not decompress (" + compression + ")");
      chunk_.clear();
      return false;
    }
    ++chunks_;
    return true;
  }

  /// Parses the record at pos_ in the chunk; true when it is a wanted message.
  bool InnerRecord(Message* out) {
    const std::size_t n = chunk_.size();
    const auto fail = [&] {
      Damage("corrupt record inside a chunk");
      chunk_.clear();
      pos_ = 0;
      done_ = true;
      return false;
    };
    if (n - pos_ < 4) return fail();
    const std::uint32_t header_len = ReadU32(chunk_.data() + pos_);
    if (header_len > n - pos_ - 4 || n - pos_ - 4 - header_len < 4) return fail();
    const char* header = chunk_.data() + pos_ + 4;
    const std::uint32_t data_len = ReadU32(header + header_len);
    const std::size_t data_at = pos_ + 8 + header_len;
    if (data_len > n - data_at) return fail();
    pos_ = data_at + data_len;
    if (!ParseFields(header, header_len, &fields_)) return fail();
    const int op = FieldOp(fields_);
    const std::uint32_t conn = FieldU32(fields_, "conn");
    if (op == kOpConnection) {
      std::map<std::string, std::string> c;
      if (!ParseFields(chunk_.data() + data_at, data_len, &c)) return fail();
      Connection& k = connections_[conn];
      k.topic = fields_.count("topic") ? fields_["topic"] : c["topic"];
      k.type = c["type"];
      k.md5 = c["md5sum"];
      k.wanted = topics_.empty() || topics_.count(k.topic) > 0;
      return false;
    }
    if (op != kOpMessage) return false;
    const auto it = connections_.find(conn);
    if (it == connections_.end() || !it->second.wanted) return false;
    const auto time = fields_.find("time");
    if (time == fields_.end() || time->second.size() != 8) return fail();
    const std::uint32_t sec = ReadU32(time->second.data()), nsec = ReadU32(time->second.data() + 4);
    out->topic = &it->second.topic;
    out->type = &it->second.type;
    out->md5 = &it->second.md5;
    out->record_ns = StampNs(sec, nsec);
    out->data = reinterpret_cast<const std::uint8_t*>(chunk_.data() + data_at);
    out->size = data_len;
    return true;
  }

  std::ifstream in_;
  std::set<std::string> topics_;
  std::uintmax_t size_ = 0, at_ = 0;
  std::string header_;
  std::vector<char> raw_, chunk_;
  std::size_t pos_ = 0, chunks_ = 0;
  bool done_ = false;
  std::map<std::string, std::string> fields_;
  std::map<std::uint32_t, Connection> connections_;
};

}  // namespace

MessageStream::MessageStream(const std::string& path, std::vector<std::string> topics) {
  RequireBagFile(path);
  try {
    impl_ = std::make_unique<IndexedImpl>(path, topics);
  } catch (const rosbag::BagException& e) {
    impl_ = std::make_unique<ScanImpl>(path, topics);
    impl_->warnings.push_back(std::string("the bag's index is missing or damaged (") + e.what() +
                              "): the file was probably cut short or never closed; reading its "
                              "chunks in order up to the damage");
  }
}

MessageStream::~MessageStream() = default;

bool MessageStream::Next(Message* out) {
  return impl_->Next(out);
}
bool MessageStream::indexed() const {
  return impl_->indexed();
}
const std::vector<std::string>& MessageStream::warnings() const {
  return impl_->warnings;
}
const std::string& MessageStream::path() const {
  return impl_->path;
}

std::vector<std::pair<std::string, std::string>> Connections(const std::string& path,
                                                             bool* indexed) {
  RequireBagFile(path);
  std::map<std::string, std::string> topics;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag);
    for (const rosbag::ConnectionInfo* c : view.getConnections())
      topics.emplace(c->topic, c->datatype);
    if (indexed != nullptr) *indexed = true;
  } catch (const rosbag::BagException&) {
    ScanImpl scan(path, {});
    Message m;
    while (scan.Next(&m))
      topics.emplace(*m.topic, *m.type);
    if (indexed != nullptr) *indexed = false;
  }
  return {topics.begin(), topics.end()};
}

std::map<std::string, std::size_t> ChunkCompressions(const std::string& path) {
  RequireBagFile(path);
  std::map<std::string, std::size_t> chunks;
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::uintmax_t at = kMagicLength;
  in.seekg(static_cast<std::streamoff>(at));
  std::string header;
  std::map<std::string, std::string> fields;
  while (size - at >= 8) {
    char len4[4];
    if (!in.read(len4, 4)) break;
    const std::uint32_t header_len = ReadU32(len4);
    if (header_len > kMaxHeaderBytes || size - at - 4 < header_len + 4ull) break;
    header.resize(header_len);
    char data4[4];
    if (!in.read(header.data(), header_len) || !in.read(data4, 4)) break;
    const std::uint32_t data_len = ReadU32(data4);
    at += 8 + static_cast<std::uintmax_t>(header_len);
    if (data_len > size - at || !ParseFields(header.data(), header.size(), &fields)) break;
    if (FieldOp(fields) == kOpChunk && data_len > 0) ++chunks[fields["compression"]];
    in.seekg(data_len, std::ios::cur);
    at += data_len;
  }
  return chunks;
}

}  // namespace furrow::datasets::bag

// MessageStream: rosbag::View when the checked bag has a usable index, else a scan of its
// complete chunks in file order (bag_check.hpp found them; bag_format.hpp reads their records).
#include "bag_stream.hpp"

#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>

#include "bag_format.hpp"

namespace furrow::datasets::bag {
namespace {

/// rosbag_storage and the ROS headers log through console_bridge to stderr; furrow reports one
/// line itself.
void SilenceRosLogging() {
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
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
    SilenceRosLogging();
    bag_.open(file, rosbag::bagmode::Read);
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

/// Without the index: the checked complete chunks in file order.
class ScanImpl : public MessageStream::Impl {
 public:
  ScanImpl(std::shared_ptr<const Layout> layout, const std::vector<std::string>& topics)
      : layout_(std::move(layout)),
        in_(layout_->path, std::ios::binary),
        topics_(topics.begin(), topics.end()) {
    path = layout_->path;
  }
  bool indexed() const override { return false; }

  bool Next(Message* out) override {
    while (!done_) {
      if (pos_ < chunk_.size()) {
        if (InnerRecord(out)) return true;
        continue;
      }
      if (next_ == layout_->chunks.size()) {
        done_ = true;
      } else {
        Load(layout_->chunks[next_++]);
      }
    }
    return false;
  }

 private:
  struct Connection {
    std::string topic, type, md5;
    bool wanted = false;
  };

  [[noreturn]] void Changed(std::uint64_t at) const {
    throw InputError(path, "byte " + std::to_string(at), "the file changed while it was read");
  }

  void Load(const Chunk& c) {
    raw_.resize(c.data_len);
    in_.seekg(static_cast<std::streamoff>(c.data_at));
    std::string why;
    if (!in_.read(raw_.data(), static_cast<std::streamsize>(raw_.size())) ||
        !DecompressChunk(c.compression, raw_.data(), raw_.size(), c.size, &chunk_, &why)) {
      Changed(c.pos);
    }
    pos_ = 0;
    chunk_at_ = c.pos;
  }

  /// Parses the record at pos_ in the chunk; true when it is a wanted message.
  bool InnerRecord(Message* out) {
    RecordView r;
    std::string why;
    if (!RecordAt(chunk_.data(), chunk_.size(), pos_, &r, &why) ||
        !fields_.Parse(chunk_.data() + r.header_at, r.header_len)) {
      Changed(chunk_at_);
    }
    pos_ = r.end;
    const int op = fields_.Op();
    const std::string_view* conn_field = fields_.Find("conn");
    if (conn_field == nullptr || conn_field->size() != 4) Changed(chunk_at_);
    const std::uint32_t conn = ReadU32(conn_field->data());
    if (op == kOpConnection) {
      const std::string_view* topic = fields_.Find("topic");
      Fields c;
      if (topic == nullptr || !c.Parse(chunk_.data() + r.data_at, r.data_len)) Changed(chunk_at_);
      const auto text = [&](const char* name) {
        const std::string_view* v = c.Find(name);
        return v == nullptr ? std::string() : std::string(*v);
      };
      Connection& k = connections_[conn];
      k.topic = std::string(*topic);
      k.type = text("type");
      k.md5 = text("md5sum");
      k.wanted = topics_.empty() || topics_.count(k.topic) > 0;
      return false;
    }
    const auto it = connections_.find(conn);
    if (op != kOpMessage || it == connections_.end() || !it->second.wanted) return false;
    const std::string_view* time = fields_.Find("time");
    if (time == nullptr || time->size() != 8) Changed(chunk_at_);
    out->topic = &it->second.topic;
    out->type = &it->second.type;
    out->md5 = &it->second.md5;
    out->record_ns = StampNs(ReadU32(time->data()), ReadU32(time->data() + 4));
    out->data = reinterpret_cast<const std::uint8_t*>(chunk_.data() + r.data_at);
    out->size = r.data_len;
    return true;
  }

  std::shared_ptr<const Layout> layout_;
  std::ifstream in_;
  std::set<std::string> topics_;
  std::vector<char> raw_, chunk_;
  std::size_t pos_ = 0, next_ = 0;
  std::uint64_t chunk_at_ = 0;
  bool done_ = false;
  Fields fields_;
  std::map<std::uint32_t, Connection> connections_;
};

}  // namespace

MessageStream::MessageStream(std::shared_ptr<const Layout> layout,
                             std::vector<std::string> topics) {
  const std::string no_index = "the bag's index is missing or damaged (";
  const std::string scanning =
      "): the file was probably cut short or never closed; reading its chunks in order up to the "
      "damage";
  if (layout->indexed) {
    try {
      impl_ = std::make_unique<IndexedImpl>(layout->path, topics);
      return;
    } catch (const rosbag::BagException& e) {  // checked, yet rosbag_storage refused it
      impl_ = std::make_unique<ScanImpl>(layout, topics);
      impl_->warnings.push_back(no_index + e.what() + scanning);
      return;
    }
  }
  const std::size_t chunks = layout->chunks.size();
  const std::string cut = layout->cut;
  impl_ = std::make_unique<ScanImpl>(layout, topics);
  impl_->warnings.push_back(no_index + layout->index_problem + scanning);
  impl_->warnings.push_back(cut + "; read " + std::to_string(chunks) +
                            " complete chunk(s) before it");
}

MessageStream::MessageStream(const std::string& path, std::vector<std::string> topics)
    : MessageStream(CheckBag(path), std::move(topics)) {}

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

std::vector<std::pair<std::string, std::string>> Connections(
    const std::shared_ptr<const Layout>& layout) {
  std::map<std::string, std::string> topics;
  if (layout->indexed) {
    SilenceRosLogging();
    try {
      rosbag::Bag bag(layout->path, rosbag::bagmode::Read);
      rosbag::View view(bag);
      for (const rosbag::ConnectionInfo* c : view.getConnections())
        topics.emplace(c->topic, c->datatype);
      return {topics.begin(), topics.end()};
    } catch (const rosbag::BagException&) {  // checked, yet refused: scanned as below
    }
  }
  MessageStream scan(layout, {});
  Message m;
  while (scan.Next(&m))
    topics.emplace(*m.topic, *m.type);
  return {topics.begin(), topics.end()};
}

std::map<std::string, std::size_t> ChunkCompressions(const Layout& layout) {
  std::map<std::string, std::size_t> chunks;
  for (const Chunk& c : layout.chunks)
    ++chunks[c.compression];
  return chunks;
}

}  // namespace furrow::datasets::bag

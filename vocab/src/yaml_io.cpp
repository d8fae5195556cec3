// DBoW2's YAML/XML vocabulary (ALGORITHM.md 3.6): node `vocabulary` with k, L, scoringType,
// weightingType, `nodes` {nodeId, parentId, weight, descriptor} (root not listed, descriptor = 32
// decimal bytes in a string) and `words` {wordId, nodeId}. DBoW3 writes the same file with each
// descriptor as "dbw3 TYPE COLS v1 ... vCOLS" (OpenCV type 0, CV_8U, and 32 columns for ORB);
// both are read. Reading is furrow's own (storage_text.hpp: cv::FileStorage's parser hangs on
// some damaged files), gzip through zlib; writing goes through cv::FileStorage, as DBoW2 does.
#include <unistd.h>
#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>

#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/vocab/io.hpp"
#include "storage_text.hpp"
#include "yaml_io.hpp"

namespace furrow::vocab {
namespace {

/// The next space-separated unsigned integer of [*p, end), or nullopt when there is none or it is
/// not one; advances *p past it.
std::optional<unsigned> NextInteger(const char** p, const char* end) {
  while (*p != end && **p == ' ')
    ++*p;
  unsigned value = 0;
  const auto [next, ec] = std::from_chars(*p, end, value);
  if (ec != std::errc() || (next != end && *next != ' ')) return std::nullopt;
  *p = next;
  return value;
}

/// A descriptor string; throws InputError(name, where, ...) when it is not one.
Descriptor ParseDescriptor(std::string_view text, const std::string& name,
                           const std::string& where) {
  const auto fail = [&](const std::string& why) { throw InputError(name, where, why); };
  std::uint8_t bytes[kDescriptorBytes];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  while (p != end && *p == ' ')
    ++p;
  if (end - p >= 5 && std::string_view(p, 5) == "dbw3 ") {  // DBoW3: "dbw3 TYPE COLS values"
    p += 4;
    const std::optional<unsigned> type = NextInteger(&p, end);
    const std::optional<unsigned> cols = NextInteger(&p, end);
    if (!type || !cols) fail("a DBoW3 descriptor needs its type and column count");
    if (*type != 0) {
      fail("DBoW3 descriptor of OpenCV type " + std::to_string(*type) +
           ": only binary (type 0, CV_8U) ORB descriptors are supported");
    }
    if (*cols != static_cast<unsigned>(kDescriptorBytes)) {
      fail("DBoW3 descriptor of " + std::to_string(*cols) + " bytes: ORB descriptors have 32");
    }
  }
  int count = 0;
  while (true) {
    while (p != end && *p == ' ')
      ++p;
    if (p == end) break;
    unsigned value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || (next != end && *next != ' ')) {
      fail("descriptor byte is not an integer: " + Excerpt(std::string_view(p, end - p)));
    }
    if (value > 255) {
      fail("descriptor byte " + std::to_string(count) + " = " + std::to_string(value) +
           " out of range 0..255");
    }
    if (count == kDescriptorBytes) fail("more than 32 descriptor bytes");
    bytes[count++] = static_cast<std::uint8_t>(value);
    p = next;
  }
  if (count != kDescriptorBytes) {
    fail("expected 32 descriptor bytes, found " + std::to_string(count));
  }
  return DescriptorFromBytes(bytes);
}

/// A whole integer, or nullopt.
std::optional<long long> ParseInteger(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long value = 0;
  const auto [next, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || next != s.data() + s.size()) return std::nullopt;
  return value;
}

/// A whole floating-point number, or nullopt.
std::optional<double> ParseReal(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0;
  const auto [next, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || next != s.data() + s.size()) return std::nullopt;
  return value;
}

/// Largest text a gzip vocabulary may inflate to (DBoW2's k=10, L=6 ORB tree is ~200 MB).
constexpr std::size_t kMaxInflatedBytes = std::size_t{1} << 30;
constexpr std::size_t kGrowBytes = std::size_t{1} << 20;

/// Every gzip member of `bytes`, inflated.
LargeVector<char> Inflate(std::string_view bytes, const std::string& path) {
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw InputError(path, "", "zlib: out of memory");
  struct End {
    z_stream* z;
    ~End() { inflateEnd(z); }
  } end{&z};
  // The size to expect: the trailer's ISIZE (the last member's size mod 2^32), which a damaged
  // file may misstate, so at most 16 times the compressed size (text vocabularies shrink ~3x).
  std::size_t hint = 0;
  if (bytes.size() >= 4) {
    for (int i = 1; i <= 4; ++i)
      hint = hint << 8 | static_cast<unsigned char>(bytes[bytes.size() - i]);
  }
  LargeVector<char> out;
  out.resize(std::max<std::size_t>(std::min({hint, bytes.size() * 16, kMaxInflatedBytes}), 4096));
  std::size_t size = 0, used = 0;  // bytes written, bytes consumed
  const auto too_big = [&] {
    throw InputError(path, "", "inflates to more than 1 GiB: not a vocabulary");
  };
  while (true) {
    if (size == out.size()) {
      if (out.size() >= kMaxInflatedBytes) too_big();
      out.resize(std::min(kMaxInflatedBytes, out.size() + std::max(out.size() / 2, kGrowBytes)));
    }
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + used));
    z.avail_in = static_cast<uInt>(std::min<std::size_t>(bytes.size() - used, 1U << 30));
    z.next_out = reinterpret_cast<Bytef*>(out.data() + size);
    z.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - size, 1U << 30));
    const uInt avail_in = z.avail_in, avail_out = z.avail_out;
    const int rc = inflate(&z, Z_NO_FLUSH);
    used += avail_in - z.avail_in;
    size += avail_out - z.avail_out;
    if (rc == Z_STREAM_END) {
      if (used == bytes.size()) break;
      if (bytes.size() - used >= 2 && static_cast<unsigned char>(bytes[used]) == 0x1f &&
          static_cast<unsigned char>(bytes[used + 1]) == 0x8b) {
        inflateReset(&z);  // another member (`cat a.gz b.gz`)
        continue;
      }
      throw InputError(
          path, "",
          std::to_string(bytes.size() - used) + " bytes after the end of the gzip stream");
    }
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw InputError(path, "",
                       std::string("damaged gzip stream: ") + (z.msg ? z.msg : "zlib error"));
    }
    if (avail_in == z.avail_in && avail_out == z.avail_out && size < out.size()) {
      throw InputError(path, "",  // no progress with input and room: never loop on it
                       used == bytes.size() ? "the gzip stream ends early (truncated file?)"
                                            : "damaged gzip stream");
    }
    if (used == bytes.size() && size < out.size()) {  // all input taken, room left, no end
      throw InputError(path, "", "the gzip stream ends early (truncated file?)");
    }
  }
  out.resize(size);
  return out;
}

/// Builds the node table from the document's events, checking each value as it comes.
class VocabularyReader : public StorageEvents {
 public:
  explicit VocabularyReader(const std::string& path) : path_(path) {}

  void BeginMap(std::size_t line) override { Open(true, line); }
  void BeginSeq(std::size_t line) override { Open(false, line); }
  void Key(std::string_view key, std::size_t) override { key_ = std::string(key); }
  void End(std::size_t line) override;
  void Scalar(std::string_view value, std::size_t line) override;

  /// The vocabulary, after the whole document.
  Vocabulary Finish();

 private:
  enum class Role { kRoot, kVocab, kNodes, kNode, kWords, kWord, kOther };
  enum Field : unsigned {  // bits of Frame::seen
    kK = 1,
    kL = 2,
    kScoring = 4,
    kWeighting = 8,
    kNodesField = 16,
    kWordsField = 32,
    kNodeId = 1,
    kParentId = 2,
    kWeight = 4,
    kDescriptor = 8,
    kWordId = 16
  };
  struct Frame {
    Role role;
    std::size_t items = 0;  // of a sequence: items so far
    unsigned seen = 0;      // of a map: fields read
  };
  struct NodeRecord {  // 56 bytes: a million of them while a big vocabulary is read
    int id = 0, parent = 0;
    double weight = 0;
    Descriptor descriptor{};
    std::uint32_t line = 0;
  };
  struct WordRecord {
    int word = 0, node = 0;
    std::uint32_t line = 0;
  };

  /// "line N, key vocabulary.nodes[3].weight" for the value about to be read at `line`.
  std::string Where(std::size_t line, const std::string& key) const {
    return "line " + std::to_string(line) + (key.empty() ? "" : ", key " + key);
  }
  [[noreturn]] void Fail(std::size_t line, const std::string& key, const std::string& why) const {
    throw InputError(path_, Where(line, key), why);
  }
  std::string NodeKey(std::size_t index, const std::string& field = "") const {
    return "vocabulary.nodes[" + std::to_string(index) + "]" + (field.empty() ? "" : "." + field);
  }
  std::string WordKey(std::size_t index, const std::string& field = "") const {
    return "vocabulary.words[" + std::to_string(index) + "]" + (field.empty() ? "" : "." + field);
  }

  /// What the value now starting is, from its parent and key (or index); checks its kind.
  Role ValueRole(bool container, bool map, std::size_t line);
  void Open(bool map, std::size_t line) {
    const Role role = ValueRole(true, map, line);
    stack_.push_back(Frame{role});
    const auto line32 = static_cast<std::uint32_t>(line);  // a file under 1 GiB has fewer lines
    if (role == Role::kNode) node_ = NodeRecord{0, 0, 0, {}, line32};
    if (role == Role::kWord) word_ = WordRecord{0, 0, line32};
  }
  /// Marks `bit` of the innermost map read; a key twice is an error.
  void Once(unsigned bit, std::size_t line, const std::string& key) {
    if (stack_.back().seen & bit) Fail(line, key, "repeated");
    stack_.back().seen |= bit;
  }
  int Integer(std::string_view value, std::size_t line, const std::string& key) const {
    const std::optional<long long> v = ParseInteger(value);
    if (!v)
      Fail(line, key, value.empty() ? "missing" : "must be an integer, not " + Excerpt(value));
    if (*v < -2147483647LL || *v > 2147483647LL) Fail(line, key, "out of range");
    return static_cast<int>(*v);
  }

  const std::string& path_;
  std::vector<Frame> stack_;
  std::string key_;  // of the value about to come, in a map
  std::optional<long long> k_, L_, scoring_, weighting_;
  std::size_t vocab_line_ = 0;
  bool have_vocab_ = false, have_nodes_ = false, have_words_ = false;
  NodeRecord node_;
  WordRecord word_;
  std::vector<NodeRecord> nodes_;
  std::vector<WordRecord> words_;
};

VocabularyReader::Role VocabularyReader::ValueRole(bool container, bool map, std::size_t line) {
  if (stack_.empty()) {
    if (!container || !map) Fail(line, "", "the document is not a mapping (no key vocabulary)");
    return Role::kRoot;
  }
  Frame& parent = stack_.back();
  const std::size_t index = parent.items++;
  switch (parent.role) {
    case Role::kRoot:
      if (key_ != "vocabulary") return Role::kOther;
      if (have_vocab_) Fail(line, "vocabulary", "repeated");
      if (!container || !map) Fail(line, "vocabulary", "not a mapping");
      have_vocab_ = true;
      vocab_line_ = line;
      return Role::kVocab;
    case Role::kVocab: {
      const std::string key = "vocabulary." + key_;
      if (key_ == "nodes" || key_ == "words") {
        const bool nodes = key_ == "nodes";
        Once(nodes ? kNodesField : kWordsField, line, key);
        if (!container || map) Fail(line, key, "missing or not a sequence");
        (nodes ? have_nodes_ : have_words_) = true;
        return nodes ? Role::kNodes : Role::kWords;
      }
      if ((key_ == "k" || key_ == "L" || key_ == "scoringType" || key_ == "weightingType") &&
          container) {
        Fail(line, key, "must be an integer");
      }
      return Role::kOther;
    }
    case Role::kNodes:
      if (!container || !map) Fail(line, NodeKey(index), "not a mapping");
      return Role::kNode;
    case Role::kWords:
      if (!container || !map) Fail(line, WordKey(index), "not a mapping");
      return Role::kWord;
    case Role::kNode:
    case Role::kWord:
      if (container) {
        const std::string key =
            (parent.role == Role::kNode ? NodeKey(nodes_.size()) : WordKey(words_.size())) + "." +
            key_;
        if (key_ == "nodeId" || key_ == "parentId" || key_ == "wordId") {
          Fail(line, key, "must be an integer");
        }
        if (key_ == "weight") Fail(line, key, "must be a finite number >= 0");
        if (key_ == "descriptor") Fail(line, key, "missing or not a string");
      }
      return Role::kOther;
    case Role::kOther:
      return Role::kOther;
  }
  return Role::kOther;
}

void VocabularyReader::Scalar(std::string_view value, std::size_t line) {
  const bool in_map =
      !stack_.empty() && (stack_.back().role == Role::kRoot || stack_.back().role == Role::kVocab ||
                          stack_.back().role == Role::kNode || stack_.back().role == Role::kWord);
  const Role parent = stack_.empty() ? Role::kOther : stack_.back().role;
  ValueRole(false, false, line);
  if (!in_map) return;
  if (parent == Role::kVocab) {
    const std::string key = "vocabulary." + key_;
    const auto read = [&](unsigned bit, std::optional<long long>* out) {
      Once(bit, line, key);
      *out = Integer(value, line, key);
    };
    if (key_ == "k") read(kK, &k_);
    if (key_ == "L") read(kL, &L_);
    if (key_ == "scoringType") read(kScoring, &scoring_);
    if (key_ == "weightingType") read(kWeighting, &weighting_);
  } else if (parent == Role::kNode) {
    const std::string key = NodeKey(nodes_.size(), key_);
    if (key_ == "nodeId") {
      Once(kNodeId, line, key);
      node_.id = Integer(value, line, key);
    } else if (key_ == "parentId") {
      Once(kParentId, line, key);
      node_.parent = Integer(value, line, key);
    } else if (key_ == "weight") {
      Once(kWeight, line, key);
      const std::optional<double> w = ParseReal(value);
      if (!w || !std::isfinite(*w) || *w < 0) Fail(line, key, "must be a finite number >= 0");
      node_.weight = *w;
    } else if (key_ == "descriptor") {
      Once(kDescriptor, line, key);
      node_.descriptor = ParseDescriptor(value, path_, Where(line, key));
    }
  } else if (parent == Role::kWord) {
    const std::string key = WordKey(words_.size(), key_);
    if (key_ == "wordId") {
      Once(kWordId, line, key);
      word_.word = Integer(value, line, key);
    } else if (key_ == "nodeId") {
      Once(kNodeId, line, key);
      word_.node = Integer(value, line, key);
    }
  }
}

void VocabularyReader::End(std::size_t) {
  const Frame frame = stack_.back();
  stack_.pop_back();
  if (frame.role == Role::kNode) {
    const std::size_t index = nodes_.size();
    const std::pair<unsigned, const char*> required[] = {{kNodeId, "nodeId"},
                                                         {kParentId, "parentId"},
                                                         {kWeight, "weight"},
                                                         {kDescriptor, "descriptor"}};
    for (const auto& [bit, field] : required) {
      if (!(frame.seen & bit)) {
        Fail(node_.line, NodeKey(index, field),
             bit == kWeight       ? "must be a finite number >= 0"
             : bit == kDescriptor ? "missing or not a string"
                                  : "missing");
      }
    }
    nodes_.push_back(node_);
  } else if (frame.role == Role::kWord) {
    const std::size_t index = words_.size();
    if (!(frame.seen & kWordId)) Fail(word_.line, WordKey(index, "wordId"), "missing");
    if (!(frame.seen & kNodeId)) Fail(word_.line, WordKey(index, "nodeId"), "missing");
    words_.push_back(word_);
  }
}

Vocabulary VocabularyReader::Finish() {
  if (!have_vocab_) throw InputError(path_, "key vocabulary", "missing");
  const auto need = [&](const std::optional<long long>& v, const char* key) {
    if (!v) Fail(vocab_line_, std::string("vocabulary.") + key, "missing");
    return *v;
  };
  VocabularyNodes t;
  t.params.k = static_cast<int>(need(k_, "k"));
  t.params.L = static_cast<int>(need(L_, "L"));
  const long long s = need(scoring_, "scoringType");
  const long long w = need(weighting_, "weightingType");
  if (s < 0 || s > 5) Fail(vocab_line_, "vocabulary.scoringType", "out of range 0..5");
  if (w < 0 || w > 3) Fail(vocab_line_, "vocabulary.weightingType", "out of range 0..3");
  t.params.scoring = static_cast<Scoring>(s);
  t.params.weighting = static_cast<Weighting>(w);
  if (!have_nodes_) Fail(vocab_line_, "vocabulary.nodes", "missing or not a sequence");

  const std::size_t n = nodes_.size() + 1;
  t.parent.assign(n, 0);
  t.descriptor.assign(n, Descriptor{});
  t.weight.assign(n, 0.0);
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const NodeRecord& r = nodes_[i];
    if (r.id < 1 || static_cast<std::size_t>(r.id) >= n || seen[r.id]) {
      Fail(r.line, NodeKey(i, "nodeId"),
           "node id " + std::to_string(r.id) + " repeated or out of range 1.." +
               std::to_string(n - 1));
    }
    if (r.parent < 0 || r.parent >= r.id) {
      Fail(r.line, NodeKey(i, "parentId"),
           "parent id " + std::to_string(r.parent) + " out of range (must be < node id " +
               std::to_string(r.id) + ")");
    }
    seen[r.id] = true;
    t.parent[r.id] = static_cast<NodeId>(r.parent);
    t.weight[r.id] = r.weight;
    t.descriptor[r.id] = r.descriptor;
  }
  nodes_ = {};
  if (const auto issue = CheckTree(t)) {
    throw InputError(path_,
                     issue->node == 0
                         ? "key vocabulary"
                         : "key vocabulary.nodes (nodeId " + std::to_string(issue->node) + ")",
                     issue->reason);
  }
  // DBoW2 numbers words as leaves in node-id order; the file's list must say the same.
  if (!have_words_) Fail(vocab_line_, "vocabulary.words", "missing or not a sequence");
  std::vector<int> children(n, 0);
  for (std::size_t i = 1; i < n; ++i)
    ++children[t.parent[i]];
  std::vector<int> expected;  // word -> node
  for (std::size_t i = 1; i < n; ++i) {
    if (children[i] == 0) expected.push_back(static_cast<int>(i));
  }
  if (words_.size() != expected.size()) {
    Fail(vocab_line_, "vocabulary.words",
         std::to_string(words_.size()) + " words listed, the tree has " +
             std::to_string(expected.size()) + " leaves");
  }
  for (std::size_t i = 0; i < words_.size(); ++i) {
    const WordRecord& r = words_[i];
    if (r.word < 0 || static_cast<std::size_t>(r.word) >= expected.size() ||
        expected[r.word] != r.node) {
      Fail(r.line, WordKey(i),
           "word " + std::to_string(r.word) + " -> node " + std::to_string(r.node) +
               " differs from DBoW2's numbering (leaves in node-id order)");
    }
  }
  return Vocabulary(std::move(t));
}

}  // namespace

Vocabulary ParseYamlVocabulary(LargeVector<char> file, const std::string& path) {
  std::string_view bytes(file.data(), file.size());
  LargeVector<char> inflated;
  if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
      static_cast<unsigned char>(bytes[1]) == 0x8b) {
    inflated = Inflate(bytes, path);
    LargeVector<char>().swap(file);  // the compressed bytes are no longer needed
    bytes = std::string_view(inflated.data(), inflated.size());
  }
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);  // a UTF-8 byte order mark
  std::size_t first = 0;
  while (first < bytes.size() && (bytes[first] == ' ' || bytes[first] == '\t' ||
                                  bytes[first] == '\r' || bytes[first] == '\n')) {
    ++first;
  }
  VocabularyReader reader(path);
  if (first < bytes.size() && bytes[first] == '<') {
    ParseXmlEvents(bytes, path, &reader);
  } else {
    ParseYamlEvents(bytes, path, &reader);
  }
  return reader.Finish();
}

void WriteYamlVocabulary(const Vocabulary& voc, const std::string& path) {
  // cv::FileStorage picks compression from the name, so the temporary keeps the extension.
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  if (ext == ".gz") ext = p.stem().extension().string() + ext;
  const std::string temp =
      (p.parent_path() / ("." + p.filename().string() + ".tmp." + std::to_string(::getpid()) + ext))
          .string();
  try {
    cv::FileStorage fs(temp, cv::FileStorage::WRITE);
    if (!fs.isOpened()) throw EnvironmentError(path + ": cannot write");
    const VocabularyNodes& t = voc.nodes();
    fs << "vocabulary"
       << "{";
    fs << "k" << t.params.k << "L" << t.params.L;
    fs << "scoringType" << static_cast<int>(t.params.scoring);
    fs << "weightingType" << static_cast<int>(t.params.weighting);
    fs << "nodes"
       << "[";
    for (std::size_t i = 1; i < voc.NodeCount(); ++i) {
      std::string d;
      for (int j = 0; j < kDescriptorBytes; ++j)
        d += std::to_string(DescriptorByte(t.descriptor[i], j)) + " ";
      fs << "{:"
         << "nodeId" << static_cast<int>(i) << "parentId" << static_cast<int>(t.parent[i])
         << "weight" << t.weight[i] << "descriptor" << d << "}";
    }
    fs << "]"
       << "words"
       << "[";
    for (WordId w = 0; w < voc.WordCount(); ++w) {
      fs << "{:"
         << "wordId" << static_cast<int>(w) << "nodeId" << static_cast<int>(voc.WordNode(w)) << "}";
    }
    fs << "]"
       << "}";
    fs.release();
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  CommitTempFile(temp, path);
}

}  // namespace furrow::vocab

// DBoW2's YAML/XML vocabulary through cv::FileStorage (ALGORITHM.md 3.6): node `vocabulary`
// with k, L, scoringType, weightingType, `nodes` {nodeId, parentId, weight, descriptor} (root
// not listed, descriptor = 32 decimal bytes in a string) and `words` {wordId, nodeId}. DBoW3
// writes the same file with each descriptor as "dbw3 TYPE COLS v1 ... vCOLS" (OpenCV type 0,
// CV_8U, and 32 columns for ORB); both are read.
#include <unistd.h>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>

#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "yaml_io.hpp"

namespace furrow::vocab {
namespace {

[[noreturn]] void FailAtKey(const std::string& name, const std::string& key,
                            const std::string& why) {
  throw InputError(name, key.empty() ? "" : "key " + key, why);
}

int Int(const cv::FileNode& n, const std::string& name, const std::string& key) {
  if (n.empty() || !n.isInt()) FailAtKey(name, key, n.empty() ? "missing" : "must be an integer");
  return static_cast<int>(n);
}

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

Descriptor ParseDescriptor(const std::string& text, const std::string& name,
                           const std::string& key) {
  std::uint8_t bytes[kDescriptorBytes];
  const char* p = text.data();
  const char* end = text.data() + text.size();
  while (p != end && *p == ' ')
    ++p;
  if (end - p >= 5 && std::string(p, 5) == "dbw3 ") {  // DBoW3: "dbw3 TYPE COLS values"
    p += 4;
    const std::optional<unsigned> type = NextInteger(&p, end);
    const std::optional<unsigned> cols = NextInteger(&p, end);
    if (!type || !cols) FailAtKey(name, key, "a DBoW3 descriptor needs its type and column count");
    if (*type != 0) {
      FailAtKey(name, key,
                "DBoW3 descriptor of OpenCV type " + std::to_string(*type) +
                    ": only binary (type 0, CV_8U) ORB descriptors are supported");
    }
    if (*cols != static_cast<unsigned>(kDescriptorBytes)) {
      FailAtKey(name, key,
                "DBoW3 descriptor of " + std::to_string(*cols) + " bytes: ORB descriptors have 32");
    }
  }
  int count = 0;
  while (true) {
    while (p != end && *p == ' ')
      ++p;
    if (p == end) break;
    unsigned value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || (next != end && *next != ' '))
      FailAtKey(name, key, "descriptor byte is not an integer");
    if (value > 255)
      FailAtKey(name, key,
                "descriptor byte " + std::to_string(count) + " = " + std::to_string(value) +
                    " out of range 0..255");
    if (count == kDescriptorBytes) FailAtKey(name, key, "more than 32 descriptor bytes");
    bytes[count++] = static_cast<std::uint8_t>(value);
    p = next;
  }
  if (count != kDescriptorBytes)
    FailAtKey(name, key, "expected 32 descriptor bytes, found " + std::to_string(count));
  return DescriptorFromBytes(bytes);
}

void ReadNodes(const cv::FileNode& nodes, const std::string& name, VocabularyNodes* t) {
  if (nodes.empty() || !nodes.isSeq())
    FailAtKey(name, "vocabulary.nodes", "missing or not a sequence");
  const std::size_t n = nodes.size() + 1;
  t->parent.assign(n, 0);
  t->descriptor.assign(n, Descriptor{});
  t->weight.assign(n, 0.0);
  std::vector<bool> seen(n, false);
  std::size_t index = 0;
  for (auto it = nodes.begin(); it != nodes.end(); ++it, ++index) {
    const cv::FileNode node = *it;
    const std::string key = "vocabulary.nodes[" + std::to_string(index) + "]";
    if (!node.isMap()) FailAtKey(name, key, "not a mapping");
    const int id = Int(node["nodeId"], name, key + ".nodeId");
    const int parent = Int(node["parentId"], name, key + ".parentId");
    if (id < 1 || static_cast<std::size_t>(id) >= n || seen[id]) {
      FailAtKey(name, key + ".nodeId",
                "node id " + std::to_string(id) + " repeated or out of range 1.." +
                    std::to_string(n - 1));
    }
    if (parent < 0 || parent >= id) {
      FailAtKey(name, key + ".parentId",
                "parent id " + std::to_string(parent) + " out of range (must be < node id " +
                    std::to_string(id) + ")");
    }
    const cv::FileNode w = node["weight"], d = node["descriptor"];
    if (w.empty() || !(w.isReal() || w.isInt()) || !std::isfinite(static_cast<double>(w)) ||
        static_cast<double>(w) < 0) {
      FailAtKey(name, key + ".weight", "must be a finite number >= 0");
    }
    if (d.empty() || !d.isString()) FailAtKey(name, key + ".descriptor", "missing or not a string");
    seen[id] = true;
    t->parent[id] = static_cast<NodeId>(parent);
    t->weight[id] = static_cast<double>(w);
    t->descriptor[id] = ParseDescriptor(static_cast<std::string>(d), name, key + ".descriptor");
  }
}

/// DBoW2 numbers words as leaves in node-id order; the file's list must say the same.
void CheckWords(const cv::FileNode& words, const std::string& name, const VocabularyNodes& t) {
  if (words.empty() || !words.isSeq())
    FailAtKey(name, "vocabulary.words", "missing or not a sequence");
  std::vector<int> children(t.parent.size(), 0);
  for (std::size_t i = 1; i < t.parent.size(); ++i)
    ++children[t.parent[i]];
  std::vector<int> expected;  // word -> node
  for (std::size_t i = 1; i < t.parent.size(); ++i) {
    if (children[i] == 0) expected.push_back(static_cast<int>(i));
  }
  if (words.size() != expected.size()) {
    FailAtKey(name, "vocabulary.words",
              std::to_string(words.size()) + " words listed, the tree has " +
                  std::to_string(expected.size()) + " leaves");
  }
  std::size_t index = 0;
  for (auto it = words.begin(); it != words.end(); ++it, ++index) {
    const std::string key = "vocabulary.words[" + std::to_string(index) + "]";
    if (!(*it).isMap()) FailAtKey(name, key, "not a mapping");
    const int word = Int((*it)["wordId"], name, key + ".wordId");
    const int node = Int((*it)["nodeId"], name, key + ".nodeId");
    if (word < 0 || static_cast<std::size_t>(word) >= expected.size() || expected[word] != node) {
      FailAtKey(name, key,
                "word " + std::to_string(word) + " -> node " + std::to_string(node) +
                    " differs from DBoW2's numbering (leaves in node-id order)");
    }
  }
}

/// OpenCV's message as one line (it ends with a newline).
std::string OneLine(std::string why) {
  for (char& c : why)
    c = c == '\n' ? ' ' : c;
  while (!why.empty() && why.back() == ' ')
    why.pop_back();
  return why;
}

Vocabulary ReadOpenedYaml(const cv::FileStorage& fs, const std::string& path);

}  // namespace

Vocabulary ReadYamlVocabulary(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) FailAtKey(path, "", "cannot open");
  } catch (const std::exception& e) {  // cv::Exception, or std::length_error from its parser
    FailAtKey(path, "", "not a readable YAML/XML file: " + OneLine(e.what()));
  }
  try {
    return ReadOpenedYaml(fs, path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // a node of an unexpected kind that the checks missed
    FailAtKey(path, "", "malformed DBoW2 vocabulary: " + OneLine(e.what()));
  }
}

namespace {

Vocabulary ReadOpenedYaml(const cv::FileStorage& fs, const std::string& path) {
  const cv::FileNode v = fs["vocabulary"];
  if (v.empty() || !v.isMap()) FailAtKey(path, "vocabulary", "missing");
  VocabularyNodes t;
  t.params.k = Int(v["k"], path, "vocabulary.k");
  t.params.L = Int(v["L"], path, "vocabulary.L");
  const int s = Int(v["scoringType"], path, "vocabulary.scoringType");
  const int w = Int(v["weightingType"], path, "vocabulary.weightingType");
  if (s < 0 || s > 5) FailAtKey(path, "vocabulary.scoringType", "out of range 0..5");
  if (w < 0 || w > 3) FailAtKey(path, "vocabulary.weightingType", "out of range 0..3");
  t.params.scoring = static_cast<Scoring>(s);
  t.params.weighting = static_cast<Weighting>(w);
  ReadNodes(v["nodes"], path, &t);
  if (const auto issue = CheckTree(t)) {
    FailAtKey(path,
              issue->node == 0 ? "vocabulary"
                               : "vocabulary.nodes (nodeId " + std::to_string(issue->node) + ")",
              issue->reason);
  }
  CheckWords(v["words"], path, t);
  return Vocabulary(std::move(t));
}

}  // namespace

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

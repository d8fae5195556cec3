// ORB-SLAM's text vocabulary (ORBvoc.txt), ALGORITHM.md 3.6: a header `k L scoring weighting`,
// then one line per non-root node, `parent is_leaf b0 .. b31 weight`, the i-th node line being
// node i. Blank lines (a trailing newline included) are skipped; every other deviation is an
// InputError naming the line.
#include <charconv>
#include <cmath>

#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::vocab {
namespace {

constexpr std::size_t kNodeTokens = 35;  // parent, is_leaf, 32 bytes, weight

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Splits a line into whitespace-separated tokens (at most max_tokens + 1 are kept).
std::size_t Tokenize(std::string_view line, std::string_view* tokens, std::size_t max_tokens) {
  std::size_t n = 0, i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i]))
      ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !IsSpace(line[i]))
      ++i;
    if (n <= max_tokens) tokens[n] = line.substr(start, i - start);
    ++n;
  }
  return n;
}

class TextParser {
 public:
  TextParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}
  VocabularyNodes Parse();

 private:
  [[noreturn]] void Fail(std::size_t line, const std::string& why) const {
    throw InputError(name_, line == 0 ? "" : "line " + std::to_string(line), why);
  }
  long Integer(std::string_view token, const char* what) const;
  bool NextLine(std::string_view* line);
  void ParseHeader(std::string_view line);
  void ParseNode(std::string_view line);
  Descriptor ParseDescriptor() const;
  double ParseWeight(std::string_view token) const;
  void Link(std::size_t parent);
  void CheckLeafFlags() const;

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0, line_ = 0;
  VocabularyNodes t_;
  std::vector<std::size_t> node_line_{0};
  std::vector<std::uint8_t> is_leaf_{0};
  std::vector<std::size_t> first_child_line_{0};
  std::vector<int> children_{0}, depth_{0};
  std::string_view tokens_[kNodeTokens + 1];
};

long TextParser::Integer(std::string_view token, const char* what) const {
  long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) {
    Fail(line_, std::string(what) + " '" + Excerpt(token) + "' is not an integer");
  }
  return value;
}

bool TextParser::NextLine(std::string_view* line) {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    for (const char c : *line) {
      if (!IsSpace(c)) return true;
    }
  }
  return false;
}

void TextParser::ParseHeader(std::string_view line) {
  const std::size_t n = Tokenize(line, tokens_, kNodeTokens);
  if (n != 4) {
    Fail(line_, "header must be 4 integers 'k L scoring weighting', found " + std::to_string(n) +
                    " tokens");
  }
  const long k = Integer(tokens_[0], "k"), L = Integer(tokens_[1], "L");
  const long s = Integer(tokens_[2], "scoring"), w = Integer(tokens_[3], "weighting");
  if (k < 2 || k > 20) Fail(line_, "k = " + std::to_string(k) + " out of range 2..20");
  if (L < 1 || L > 10) Fail(line_, "L = " + std::to_string(L) + " out of range 1..10");
  if (s < 0 || s > 5) Fail(line_, "scoring = " + std::to_string(s) + " out of range 0..5");
  if (w < 0 || w > 3) Fail(line_, "weighting = " + std::to_string(w) + " out of range 0..3");
  t_.params = {static_cast<int>(k), static_cast<int>(L), static_cast<Weighting>(w),
               static_cast<Scoring>(s)};
  t_.parent.push_back(0);
  t_.descriptor.push_back(Descriptor{});
  t_.weight.push_back(0.0);
}

void TextParser::ParseNode(std::string_view line) {
  const std::size_t id = t_.parent.size();
  if (id >= MaxNodeCount(t_.params.k, t_.params.L)) {
    Fail(line_, "more node lines than a tree with k = " + std::to_string(t_.params.k) +
                    " and L = " + std::to_string(t_.params.L) + " can hold");
  }
  const std::size_t n = Tokenize(line, tokens_, kNodeTokens);
  if (n != kNodeTokens) {
    Fail(line_, "expected 35 tokens (parent is_leaf 32 descriptor bytes weight), found " +
                    std::to_string(n));
  }
  const long parent = Integer(tokens_[0], "parent id");
  if (parent < 0 || static_cast<std::size_t>(parent) >= id) {
    Fail(line_, "parent id " + std::to_string(parent) + " out of range (must be < node id " +
                    std::to_string(id) + ")");
  }
  const long leaf = Integer(tokens_[1], "is_leaf");
  if (leaf != 0 && leaf != 1) Fail(line_, "is_leaf must be 0 or 1, got " + std::to_string(leaf));
  const Descriptor d = ParseDescriptor();
  const double weight = ParseWeight(tokens_[34]);
  Link(static_cast<std::size_t>(parent));
  t_.parent.push_back(static_cast<NodeId>(parent));
  t_.descriptor.push_back(d);
  t_.weight.push_back(weight);
  node_line_.push_back(line_);
  is_leaf_.push_back(static_cast<std::uint8_t>(leaf));
}

Descriptor TextParser::ParseDescriptor() const {
  std::uint8_t bytes[kDescriptorBytes];
  for (int j = 0; j < kDescriptorBytes; ++j) {
    const long b = Integer(tokens_[2 + j], "descriptor byte");
    if (b < 0 || b > 255) {
      Fail(line_, "descriptor byte " + std::to_string(j) + " = " + std::to_string(b) +
                      " out of range 0..255");
    }
    bytes[j] = static_cast<std::uint8_t>(b);
  }
  return DescriptorFromBytes(bytes);
}

double TextParser::ParseWeight(std::string_view token) const {
  double weight = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), weight);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(weight) ||
      weight < 0) {
    Fail(line_, "weight '" + Excerpt(token) + "' is not a finite number >= 0");
  }
  return weight;
}

/// Structure checks of a new child of p, as the line is read: p not a leaf, at most k
/// children, depth <= L.
void TextParser::Link(std::size_t p) {
  if (is_leaf_[p]) {
    Fail(line_, "parent " + std::to_string(p) + " (line " + std::to_string(node_line_[p]) +
                    ") is marked as a leaf");
  }
  if (++children_[p] > t_.params.k) {
    Fail(line_, "node " + std::to_string(p) + " gets more than k = " + std::to_string(t_.params.k) +
                    " children");
  }
  if (depth_[p] + 1 > t_.params.L) {
    Fail(line_, "node depth " + std::to_string(depth_[p] + 1) +
                    " exceeds L = " + std::to_string(t_.params.L));
  }
  children_.push_back(0);
  depth_.push_back(depth_[p] + 1);
}

void TextParser::CheckLeafFlags() const {
  for (std::size_t i = 1; i < t_.parent.size(); ++i) {
    if (!is_leaf_[i] && children_[i] == 0) {
      Fail(node_line_[i], "node " + std::to_string(i) + " is marked as inner (is_leaf 0) but " +
                              "has no children");
    }
  }
}

VocabularyNodes TextParser::Parse() {
  std::string_view line;
  if (!NextLine(&line)) Fail(0, "empty file: no 'k L scoring weighting' header");
  ParseHeader(line);
  while (NextLine(&line))
    ParseNode(line);
  if (t_.parent.size() < 2) Fail(0, "no words: the file has a header but no node lines");
  CheckLeafFlags();
  if (const auto issue = CheckTree(t_)) Fail(node_line_.at(issue->node), issue->reason);
  return std::move(t_);
}

template <typename T>
void AppendNumber(std::string& out, T value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  out.append(buf, end);
}

}  // namespace

Vocabulary ParseText(std::string_view text, const std::string& name) {
  return Vocabulary(TextParser(text, name).Parse());
}

std::string FormatText(const Vocabulary& voc) {
  const VocabularyNodes& t = voc.nodes();
  std::string out;
  out.reserve(voc.NodeCount() * 140);
  out += std::to_string(t.params.k) + " " + std::to_string(t.params.L) + "  " +
         std::to_string(static_cast<int>(t.params.scoring)) + " " +
         std::to_string(static_cast<int>(t.params.weighting)) + "\n";
  for (std::size_t i = 1; i < voc.NodeCount(); ++i) {
    const bool leaf = voc.IsLeaf(static_cast<NodeId>(i));
    AppendNumber(out, t.parent[i]);
    out += leaf ? " 1 " : " 0 ";
    for (int j = 0; j < kDescriptorBytes; ++j) {
      AppendNumber(out, unsigned{DescriptorByte(t.descriptor[i], j)});
      out += ' ';
    }
    out += ' ';
    AppendNumber(out, t.weight[i]);
    out += '\n';
  }
  return out;
}

}  // namespace furrow::vocab

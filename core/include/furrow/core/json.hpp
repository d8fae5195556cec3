// JSON writing for every machine-readable output of furrow (`furrow eval --json`, metrics.json,
// loops.json, `furrow pgo --json`, `furrow loops verify --json`): the two primitives, a quoted,
// escaped string and a number in the shortest form that reads back to the same double, and
// JsonWriter, which builds a document from them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace furrow {

/// `value` in quotes with JSON escapes (quote, backslash, control characters as \u00XX).
std::string JsonQuote(const std::string& value);

/// Shortest form that reads back to the same double; "null" when not finite.
std::string JsonNumber(double value);

/// Builds one JSON document, keys in the order written. A container is laid out one element per
/// line (kLines: two spaces per level, every line after `indent` spaces) or on one line
/// (kInline: {"a": 1, "b": [1, 2]}); a container inside an inline one is inline. `key` is
/// ignored at the top level and inside arrays. Numbers are JsonNumber's.
class JsonWriter {
 public:
  enum class Layout { kLines, kInline };

  explicit JsonWriter(int indent = 0) : indent_(indent) {}

  void BeginObject(const std::string& key = "", Layout layout = Layout::kLines);
  void EndObject();
  void BeginArray(const std::string& key = "", Layout layout = Layout::kLines);
  void EndArray();
  void Number(const std::string& key, double value);
  /// null when absent.
  void Number(const std::string& key, std::optional<double> value);
  void Integer(const std::string& key, long long value);
  void String(const std::string& key, const std::string& value);
  void Bool(const std::string& key, bool value);
  void Null(const std::string& key);
  /// An inline array of numbers: "key": [1, 2, 3].
  void NumberArray(const std::string& key, const std::vector<double>& values);
  /// A value written elsewhere (a whole JSON document), as it is.
  void Raw(const std::string& key, const std::string& json);

  const std::string& str() const { return out_; }

 private:
  struct Level {
    char close;    // ']' or '}'
    bool in_line;  // kInline, or inside an inline container
    bool empty;    // no element yet
  };
  void Open(const std::string& key, char open, char close, Layout layout);
  void Close();
  void Prefix(const std::string& key);
  void NewLine(std::size_t depth);

  std::string out_;
  std::vector<Level> levels_;  // one per open container
  int indent_;
};

}  // namespace furrow

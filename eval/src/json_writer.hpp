// A small JSON writer for furrow's machine-readable results: objects, arrays, numbers (shortest
// round-trip form, non-finite as null), strings (escaped), booleans, two-space indentation.
#pragma once

#include <string>
#include <vector>

#include "furrow/core/json.hpp"

namespace furrow::eval {

class JsonWriter {
 public:
  /// indent: spaces in front of every line of the document.
  explicit JsonWriter(int indent = 0) : base_indent_(indent) {}

  /// key is ignored at the top level and inside arrays.
  void BeginObject(const std::string& key = "");
  void EndObject();
  void BeginArray(const std::string& key = "");
  void EndArray();
  void Number(const std::string& key, double value);
  void Integer(const std::string& key, long long value);
  void String(const std::string& key, const std::string& value);
  void Bool(const std::string& key, bool value);
  /// A short list of numbers on one line: "key": [1, 2, 3].
  void NumberArray(const std::string& key, const std::vector<double>& values);

  const std::string& str() const { return out_; }

 private:
  void Open(const std::string& key, char bracket);
  void Close(char bracket);
  void Prefix(const std::string& key);
  void NewLine(std::size_t depth);

  std::string out_;
  std::vector<bool> in_array_;  // one entry per open container
  std::vector<bool> empty_;     // whether that container has no element yet
  int base_indent_;
};

using furrow::JsonNumber;  // furrow/core/json.hpp
using furrow::JsonQuote;

}  // namespace furrow::eval

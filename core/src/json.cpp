#include "furrow/core/json.hpp"

#include <cmath>
#include <cstdio>

#include "furrow/core/format.hpp"

namespace furrow {

std::string JsonQuote(const std::string& value) {
  std::string out = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string JsonNumber(double value) {
  return std::isfinite(value) ? Shortest(value) : "null";
}

void JsonWriter::BeginObject(const std::string& key, Layout layout) {
  Open(key, '{', '}', layout);
}
void JsonWriter::EndObject() {
  Close();
}
void JsonWriter::BeginArray(const std::string& key, Layout layout) {
  Open(key, '[', ']', layout);
}
void JsonWriter::EndArray() {
  Close();
}

void JsonWriter::Number(const std::string& key, double value) {
  Prefix(key);
  out_ += JsonNumber(value);
}

void JsonWriter::Number(const std::string& key, std::optional<double> value) {
  Prefix(key);
  out_ += value ? JsonNumber(*value) : "null";
}

void JsonWriter::Integer(const std::string& key, long long value) {
  Prefix(key);
  out_ += std::to_string(value);
}

void JsonWriter::String(const std::string& key, const std::string& value) {
  Prefix(key);
  out_ += JsonQuote(value);
}

void JsonWriter::Bool(const std::string& key, bool value) {
  Prefix(key);
  out_ += value ? "true" : "false";
}

void JsonWriter::Null(const std::string& key) {
  Prefix(key);
  out_ += "null";
}

void JsonWriter::NumberArray(const std::string& key, const std::vector<double>& values) {
  BeginArray(key, Layout::kInline);
  for (double v : values)
    Number("", v);
  EndArray();
}

void JsonWriter::Raw(const std::string& key, const std::string& json) {
  Prefix(key);
  out_ += json;
}

void JsonWriter::Open(const std::string& key, char open, char close, Layout layout) {
  Prefix(key);
  out_ += open;
  const bool in_line = layout == Layout::kInline || (!levels_.empty() && levels_.back().in_line);
  levels_.push_back({close, in_line, true});
}

void JsonWriter::Close() {
  const Level level = levels_.back();
  levels_.pop_back();
  if (!level.in_line && !level.empty) NewLine(levels_.size());
  out_ += level.close;
}

void JsonWriter::Prefix(const std::string& key) {
  if (levels_.empty()) {
    out_.append(static_cast<std::size_t>(indent_), ' ');
    return;
  }
  Level& level = levels_.back();
  if (!level.empty) out_ += level.in_line ? ", " : ",";
  if (!level.in_line) NewLine(levels_.size());
  level.empty = false;
  if (level.close == '}') out_ += JsonQuote(key) + ": ";
}

void JsonWriter::NewLine(std::size_t depth) {
  out_ += '\n';
  out_.append(static_cast<std::size_t>(indent_) + 2 * depth, ' ');
}

}  // namespace furrow

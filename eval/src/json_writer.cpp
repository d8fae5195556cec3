#include "json_writer.hpp"

namespace furrow::eval {

void JsonWriter::BeginObject(const std::string& key) {
  Open(key, '{');
}
void JsonWriter::EndObject() {
  Close('}');
}
void JsonWriter::BeginArray(const std::string& key) {
  Open(key, '[');
}
void JsonWriter::EndArray() {
  Close(']');
}

void JsonWriter::Number(const std::string& key, double value) {
  Prefix(key);
  out_ += JsonNumber(value);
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

void JsonWriter::NumberArray(const std::string& key, const std::vector<double>& values) {
  Prefix(key);
  out_ += '[';
  for (std::size_t i = 0; i < values.size(); ++i)
    out_ += (i ? ", " : "") + JsonNumber(values[i]);
  out_ += ']';
}

void JsonWriter::Open(const std::string& key, char bracket) {
  Prefix(key);
  out_ += bracket;
  in_array_.push_back(bracket == '[');
  empty_.push_back(true);
}

void JsonWriter::Close(char bracket) {
  const bool was_empty = empty_.back();
  in_array_.pop_back();
  empty_.pop_back();
  if (!was_empty) NewLine(in_array_.size());
  out_ += bracket;
}

void JsonWriter::Prefix(const std::string& key) {
  if (in_array_.empty()) {
    out_.append(static_cast<std::size_t>(base_indent_), ' ');
    return;
  }
  if (!empty_.back()) out_ += ',';
  empty_.back() = false;
  NewLine(in_array_.size());
  if (!in_array_.back()) out_ += JsonQuote(key) + ": ";
}

void JsonWriter::NewLine(std::size_t depth) {
  out_ += '\n';
  out_.append(static_cast<std::size_t>(base_indent_) + 2 * depth, ' ');
}

}  // namespace furrow::eval

// Readers for the report tests: a strict JSON parser (fails on NaN, trailing commas, bad
// escapes), a well-formedness check of XML/SVG (balanced tags, quoted attributes, no raw '<' or
// stray '&' in text) and a CSV splitter (RFC 4180 quotes). Small on purpose: test code only.
#pragma once

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace furrow::report::testing {

struct Json {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Json> array;
  std::vector<std::pair<std::string, Json>> object;  ///< in file order

  /// The member `key` of an object; a null value when absent (so that lookups chain).
  const Json& Find(const std::string& key) const {
    static const Json kAbsent;
    for (const auto& [k, v] : object)
      if (k == key) return v;
    return kAbsent;
  }
  bool Has(const std::string& key) const {
    for (const auto& [k, v] : object)
      if (k == key) return true;
    return false;
  }
  bool IsNumber() const { return type == Type::kNumber; }
};

class JsonParser {
 public:
  /// The value of `text`, nullopt (with error()) when it is not exactly one JSON value.
  std::optional<Json> Parse(const std::string& text) {
    text_ = &text;
    at_ = 0;
    error_.clear();
    Json value;
    if (!Value(&value)) return std::nullopt;
    Space();
    if (at_ != text.size()) return Fail("trailing text");
    return value;
  }
  const std::string& error() const { return error_; }

 private:
  std::nullopt_t Fail(const std::string& what) {
    error_ = what + " at offset " + std::to_string(at_);
    return std::nullopt;
  }
  bool Failed(const std::string& what) {
    Fail(what);
    return false;
  }
  void Space() {
    while (at_ < text_->size() && std::string(" \t\r\n").find((*text_)[at_]) != std::string::npos)
      ++at_;
  }
  bool Eat(char c) {
    Space();
    if (at_ < text_->size() && (*text_)[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  bool Word(const char* word) {
    const std::string w(word);
    if (text_->compare(at_, w.size(), w) != 0) return false;
    at_ += w.size();
    return true;
  }
  bool String(std::string* out) {
    if (!Eat('"')) return Failed("expected a string");
    while (at_ < text_->size()) {
      const char c = (*text_)[at_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return Failed("control character in a string");
      if (c != '\\') {
        *out += c;
        continue;
      }
      if (at_ >= text_->size()) break;
      const char e = (*text_)[at_++];
      const std::string simple = "\"\\/bfnrt", meaning = "\"\\/\b\f\n\r\t";
      if (simple.find(e) != std::string::npos) {
        *out += meaning[simple.find(e)];
      } else if (e == 'u' && at_ + 4 <= text_->size()) {
        const long code = std::strtol(text_->substr(at_, 4).c_str(), nullptr, 16);
        at_ += 4;
        if (code >= 0x80) return Failed("non-ASCII \\u escape (not needed by these tests)");
        *out += static_cast<char>(code);
      } else {
        return Failed("bad escape");
      }
    }
    return Failed("unterminated string");
  }
  bool Value(Json* v) {
    Space();
    if (at_ >= text_->size()) return Failed("expected a value");
    const char c = (*text_)[at_];
    if (c == '{') {
      ++at_;
      v->type = Json::Type::kObject;
      if (Eat('}')) return true;
      do {
        std::string key;
        Json member;
        if (!String(&key)) return false;
        if (!Eat(':')) return Failed("expected ':'");
        if (!Value(&member)) return false;
        v->object.emplace_back(key, std::move(member));
      } while (Eat(','));
      return Eat('}') || Failed("expected '}'");
    }
    if (c == '[') {
      ++at_;
      v->type = Json::Type::kArray;
      if (Eat(']')) return true;
      do {
        v->array.emplace_back();
        if (!Value(&v->array.back())) return false;
      } while (Eat(','));
      return Eat(']') || Failed("expected ']'");
    }
    if (c == '"') {
      v->type = Json::Type::kString;
      return String(&v->string);
    }
    if (Word("null")) return true;
    if (Word("true") || Word("false")) {
      v->type = Json::Type::kBool;
      v->boolean = (*text_)[at_ - 4] == 't';
      return true;
    }
    const std::size_t start = at_;
    if (at_ < text_->size() && (*text_)[at_] == '-') ++at_;
    while (at_ < text_->size() &&
           std::string("0123456789.eE+-").find((*text_)[at_]) != std::string::npos)
      ++at_;
    const std::string number = text_->substr(start, at_ - start);
    if (number.empty() || number == "-" || !std::isdigit(static_cast<unsigned char>(number.back())))
      return Failed("expected a value");
    char* end = nullptr;
    v->type = Json::Type::kNumber;
    v->number = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size() || !std::isfinite(v->number))
      return Failed("bad number '" + number + "'");
    return true;
  }

  const std::string* text_ = nullptr;
  std::size_t at_ = 0;
  std::string error_;
};

/// Empty when `doc` is one well-formed XML element (an optional <?xml ...?> declaration first):
/// tags balanced and properly nested, attribute values quoted, text and attribute values free of
/// '<' and of '&' that does not start an entity. Else what is wrong, and where.
inline std::string XmlProblem(const std::string& doc) {
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  const auto where = [&](std::size_t at) { return " at offset " + std::to_string(at); };
  const auto entity_ok = [&](std::size_t at) {
    const std::size_t semi = doc.find(';', at);
    if (semi == std::string::npos || semi - at > 8) return false;
    const std::string name = doc.substr(at + 1, semi - at - 1);
    return name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos" ||
           (name.size() > 1 && name[0] == '#');
  };
  if (doc.rfind("<?xml", 0) == 0) i = doc.find("?>") + 2;
  while (i < doc.size()) {
    const char c = doc[i];
    if (c == '&') {
      if (!entity_ok(i)) return "stray '&'" + where(i);
      ++i;
      continue;
    }
    if (c == '>') return "stray '>'" + where(i);
    if (c != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(c)))
        return "text outside the root" + where(i);
      ++i;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      const std::size_t end = doc.find("-->", i);
      if (end == std::string::npos) return "unterminated comment" + where(i);
      i = end + 3;
      continue;
    }
    const bool closing = i + 1 < doc.size() && doc[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < doc.size() && (std::isalnum(static_cast<unsigned char>(doc[j])) || doc[j] == '-' ||
                              doc[j] == ':' || doc[j] == '_'))
      ++j;
    const std::string name = doc.substr(name_start, j - name_start);
    if (name.empty()) return "'<' without a tag name" + where(i);
    if (closing) {
      if (open.empty() || open.back() != name) return "unbalanced </" + name + ">" + where(i);
      open.pop_back();
      if (j >= doc.size() || doc[j] != '>') return "bad closing tag" + where(i);
      i = j + 1;
      continue;
    }
    // Attributes: name="value" or name='value'.
    bool self_closing = false;
    while (true) {
      while (j < doc.size() && std::isspace(static_cast<unsigned char>(doc[j])))
        ++j;
      if (j >= doc.size()) return "unterminated tag <" + name + where(i);
      if (doc[j] == '>') break;
      if (doc.compare(j, 2, "/>") == 0) {
        self_closing = true;
        ++j;
        break;
      }
      const std::size_t attr = j;
      while (j < doc.size() && doc[j] != '=' && doc[j] != '>' &&
             !std::isspace(static_cast<unsigned char>(doc[j])))
        ++j;
      if (j == attr || j >= doc.size() || doc[j] != '=')
        return "attribute without a value" + where(j);
      ++j;
      if (j >= doc.size() || (doc[j] != '"' && doc[j] != '\''))
        return "unquoted attribute" + where(j);
      const char quote = doc[j];
      const std::size_t end = doc.find(quote, j + 1);
      if (end == std::string::npos) return "unterminated attribute" + where(j);
      for (std::size_t k = j + 1; k < end; ++k) {
        if (doc[k] == '<') return "'<' in an attribute" + where(k);
        if (doc[k] == '&' && !entity_ok(k)) return "stray '&' in an attribute" + where(k);
      }
      j = end + 1;
    }
    if (open.empty()) ++roots;
    if (roots > 1) return "more than one root element" + where(i);
    if (!self_closing) open.push_back(name);
    i = j + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  if (roots != 1) return "no root element";
  return "";
}

/// Lines of a CSV text (the last line ends with '\n'), each split at commas outside quotes.
inline std::vector<std::vector<std::string>> ReadCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      cell.clear();
      rows.push_back(row);
      row.clear();
    } else {
      cell += c;
    }
  }
  if (!cell.empty() || !row.empty()) {
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

/// The columns of a CSV header row by name.
inline std::map<std::string, std::size_t> Columns(const std::vector<std::string>& header) {
  std::map<std::string, std::size_t> columns;
  for (std::size_t i = 0; i < header.size(); ++i)
    columns[header[i]] = i;
  return columns;
}

/// Occurrences of `needle` in `text`.
inline std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

}  // namespace furrow::report::testing

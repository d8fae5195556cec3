// YAML and OpenCV XML as event streams (storage_text.hpp). Every loop advances the position or
// ends; nesting is capped at kMaxStorageDepth; each error names the line.
#include "storage_text.hpp"

#include <string>

#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"

namespace furrow::vocab {
namespace {

bool IsInlineSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}
bool IsBlankOrEnd(char c) {
  return c == '\0' || c == '\n' || IsInlineSpace(c);
}

/// Text files only: a control byte (other than tab, CR and LF) means the file is something else.
void CheckTextBytes(std::string_view t, const std::string& name) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c == '\n') {
      ++line;
    } else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
      throw InputError(name, "line " + std::to_string(line),
                       "control byte " + Excerpt(t.substr(i, 1)) + ": not a text file");
    }
  }
}

/// Appends code point `cp` as UTF-8.
void AppendUtf8(unsigned long cp, std::string* out) {
  if (cp < 0x80) {
    *out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    *out += static_cast<char>(0xC0 | (cp >> 6));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    *out += static_cast<char>(0xE0 | (cp >> 12));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    *out += static_cast<char>(0xF0 | (cp >> 18));
    *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Shared by both parsers: position, line and messages.
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& name) : t_(text), name_(name) {}

 protected:
  char Peek(std::size_t ahead = 0) const { return p_ + ahead < t_.size() ? t_[p_ + ahead] : '\0'; }
  bool AtEnd() const { return p_ >= t_.size(); }
  std::size_t Column() const { return p_ - line_start_; }
  /// Moves past one character, counting lines.
  void Step() {
    if (t_[p_] == '\n') {
      ++line_;
      line_start_ = p_ + 1;
    }
    ++p_;
  }
  bool LooksAt(std::string_view s) const { return t_.substr(p_, s.size()) == s; }
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(name_, "line " + std::to_string(line_), why);
  }
  void Enter(int depth) const {
    if (depth >= kMaxStorageDepth) {
      Fail("nested deeper than " + std::to_string(kMaxStorageDepth) + " levels");
    }
  }

  std::string_view t_;
  const std::string& name_;
  std::size_t p_ = 0;
  std::size_t line_ = 1;
  std::size_t line_start_ = 0;
};

class YamlParser : Cursor {
 public:
  YamlParser(std::string_view text, const std::string& name, StorageEvents* events)
      : Cursor(text, name), ev_(events) {}

  void Document() {
    while (true) {  // directives (%YAML:1.0, %YAML 1.2, %TAG), each a line of its own
      SkipBlank();
      if (AtEnd()) return;
      if (Column() != 0 || Peek() != '%') break;
      SkipToLineEnd();
    }
    if (AtMarker("---")) p_ += 3;
    SkipBlank();
    SkipTag(false);
    SkipBlank();
    if (AtEnd() || AtMarker("...") || AtMarker("---")) return;  // an empty document
    BlockNode(0);
    SkipBlank();
    if (!AtEnd() && !AtMarker("...") && !AtMarker("---")) {
      Fail("unexpected text after the document: " + Excerpt(RestOfLine()));
    }
  }

 private:
  /// A document marker (--- or ...) at the start of this line.
  bool AtMarker(std::string_view marker) const {
    return Column() == 0 && LooksAt(marker) && IsBlankOrEnd(Peek(3));
  }
  std::string_view RestOfLine() const {
    const std::size_t end = t_.find('\n', p_);
    return t_.substr(p_, end == std::string_view::npos ? std::string_view::npos : end - p_);
  }
  void SkipToLineEnd() {
    while (!AtEnd() && Peek() != '\n')
      ++p_;
  }
  void SkipInlineSpace() {
    while (IsInlineSpace(Peek()))
      ++p_;
  }
  bool AtLineEnd() const { return AtEnd() || Peek() == '\n' || Peek() == '#'; }
  bool AtSeqEntry() const { return Peek() == '-' && IsBlankOrEnd(Peek(1)); }

  /// Skips spaces, comments and line breaks up to the next content. Tabs separate tokens but
  /// may not indent a line that has content.
  void SkipBlank() {
    while (!AtEnd()) {
      if (p_ == line_start_) {
        while (Peek() == ' ')
          ++p_;
        if (Peek() == '\t') {
          std::size_t q = p_;
          while (q < t_.size() && IsInlineSpace(t_[q]))
            ++q;
          if (q < t_.size() && t_[q] != '\n' && t_[q] != '#') {
            Fail("tab in the indentation (YAML indents with spaces)");
          }
          p_ = q;
        }
      }
      SkipInlineSpace();
      if (Peek() == '#') SkipToLineEnd();
      if (AtEnd() || Peek() != '\n') return;
      Step();
    }
  }

  /// Skips a tag (!!opencv-matrix, !foo) if one is here: types are the reader's business.
  void SkipTag(bool in_flow) {
    if (Peek() != '!') return;
    while (!AtEnd() && !IsBlankOrEnd(Peek()) &&
           !(in_flow && (Peek() == ',' || Peek() == '}' || Peek() == ']'))) {
      ++p_;
    }
    SkipInlineSpace();
  }

  /// Whether this line, from here, starts KEY: (a colon followed by a blank or the line's end).
  bool BlockKeyAhead() const {
    std::size_t q = p_;
    const char c = Peek();
    if (c == '"' || c == '\'') {
      for (++q; q < t_.size() && t_[q] != '\n'; ++q) {
        if (c == '"' && t_[q] == '\\') {
          ++q;
        } else if (t_[q] == c) {
          if (c != '\'' || q + 1 == t_.size() || t_[q + 1] != '\'') break;
          ++q;  // '' inside single quotes
        }
      }
      if (q >= t_.size() || t_[q] != c) return false;
      for (++q; q < t_.size() && IsInlineSpace(t_[q]); ++q) {
      }
      return q < t_.size() && t_[q] == ':' && (q + 1 == t_.size() || IsBlankOrEnd(t_[q + 1]));
    }
    if (c == '{' || c == '[' || c == '#' || c == '&' || c == '*' || c == '!' || c == '|' ||
        c == '>') {
      return false;
    }
    for (; q < t_.size() && t_[q] != '\n'; ++q) {
      if (t_[q] == ':' && (q + 1 == t_.size() || IsBlankOrEnd(t_[q + 1]))) return true;
      if (t_[q] == '#' && q > p_ && IsInlineSpace(t_[q - 1])) return false;
    }
    return false;
  }

  /// A node in block context; the caller is at its first character.
  void BlockNode(int depth) {
    if (AtSeqEntry()) return BlockSeq(Column(), depth);
    if (BlockKeyAhead()) return BlockMap(Column(), depth);
    InlineNode(depth);
    EndOfLine();
  }

  /// After a value on its line: only spaces or a comment may follow.
  void EndOfLine() {
    SkipInlineSpace();
    if (!AtLineEnd()) Fail("unexpected text after a value: " + Excerpt(RestOfLine()));
  }

  /// Whether the block that started at `column` goes on at the current position.
  bool BlockContinues(std::size_t column) const {
    return !AtEnd() && !AtMarker("...") && !AtMarker("---") && Column() >= column;
  }

  void BlockMap(std::size_t column, int depth) {
    Enter(depth);
    ev_->BeginMap(line_);
    while (true) {
      const std::size_t key_line = line_;
      ev_->Key(BlockKey(), key_line);
      SkipInlineSpace();
      SkipTag(false);
      if (AtLineEnd()) {  // the value is on the next lines, or null
        SkipBlank();
        if (BlockContinues(column + 1)) {
          BlockNode(depth + 1);
        } else if (BlockContinues(column) && Column() == column && AtSeqEntry()) {
          BlockSeq(column, depth + 1);  // "key:\n- item": a sequence may sit at its key's column
        } else {
          ev_->Scalar("", key_line);
        }
      } else {
        if (AtSeqEntry()) Fail("a block sequence cannot start on its key's line");
        InlineNode(depth + 1);
        EndOfLine();
      }
      SkipBlank();
      if (!BlockContinues(column)) break;
      if (Column() > column) Fail("unexpected indentation: " + Excerpt(RestOfLine()));
      if (!BlockKeyAhead()) Fail("expected KEY: VALUE, found " + Excerpt(RestOfLine()));
    }
    ev_->End(line_);
  }

  void BlockSeq(std::size_t column, int depth) {
    Enter(depth);
    ev_->BeginSeq(line_);
    while (true) {
      const std::size_t item_line = line_;
      ++p_;  // the '-'
      SkipInlineSpace();
      SkipTag(false);
      if (AtLineEnd()) {
        SkipBlank();
        if (BlockContinues(column + 1)) {
          BlockNode(depth + 1);
        } else {
          ev_->Scalar("", item_line);
        }
      } else if (AtSeqEntry()) {
        BlockSeq(Column(), depth + 1);
      } else if (BlockKeyAhead()) {
        BlockMap(Column(), depth + 1);  // "- key: value": a map whose keys sit at that column
      } else {
        InlineNode(depth + 1);
        EndOfLine();
      }
      SkipBlank();
      if (!BlockContinues(column)) break;
      if (Column() > column) Fail("unexpected indentation: " + Excerpt(RestOfLine()));
      if (!AtSeqEntry()) break;  // the next key of the map that holds this sequence
    }
    ev_->End(line_);
  }

  /// KEY: in block context (BlockKeyAhead said so); moves past the colon.
  std::string BlockKey() {
    std::string key;
    if (Peek() == '"' || Peek() == '\'') {
      key = std::string(Quoted());
      SkipInlineSpace();
    } else {
      const std::size_t start = p_;
      while (!(Peek() == ':' && IsBlankOrEnd(Peek(1))))
        ++p_;
      std::size_t end = p_;
      while (end > start && IsInlineSpace(t_[end - 1]))
        --end;
      key = std::string(t_.substr(start, end - start));
    }
    if (key.empty()) Fail("empty key");
    ++p_;  // the ':'
    return key;
  }

  /// A flow collection, a quoted scalar or a plain scalar that ends with the line.
  void InlineNode(int depth) {
    const char c = Peek();
    if (c == '{' || c == '[') return FlowNode(depth);
    CheckScalarStart();
    const std::size_t line = line_;
    if (c == '"' || c == '\'') {
      ev_->Scalar(Quoted(), line);
      return;
    }
    const std::size_t start = p_;
    while (!AtEnd() && Peek() != '\n' &&
           !(Peek() == '#' && p_ > start && IsInlineSpace(t_[p_ - 1])))
      ++p_;
    std::size_t end = p_;
    while (end > start && IsInlineSpace(t_[end - 1]))
      --end;
    ev_->Scalar(t_.substr(start, end - start), line);
  }

  void CheckScalarStart() const {
    const char c = Peek();
    if (c == '&' || c == '*') Fail("anchors and aliases (& *) are not supported");
    if (c == '|' || c == '>') Fail("block scalars (| >) are not supported");
    if (c == '?' && IsBlankOrEnd(Peek(1))) Fail("complex keys (?) are not supported");
  }

  /// A node in flow context ({...}, [...] or a scalar), which may span lines.
  void FlowNode(int depth) {
    SkipBlank();
    SkipTag(true);
    SkipBlank();
    const char c = Peek();
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      const std::size_t open_line = line_;
      const auto not_closed = [&] {
        Fail(std::string(c == '{' ? "the mapping" : "the sequence") + " opened at line " +
             std::to_string(open_line) + " is not closed");
      };
      Enter(depth);
      if (c == '{') {
        ev_->BeginMap(line_);
      } else {
        ev_->BeginSeq(line_);
      }
      ++p_;
      while (true) {
        SkipBlank();
        if (AtEnd()) not_closed();
        if (Peek() == close) break;
        if (c == '{') {
          const std::size_t key_line = line_;
          const std::string key = FlowKey();
          SkipBlank();
          if (Peek() != ':') Fail("expected ':' after the key " + Excerpt(key));
          ++p_;
          ev_->Key(key, key_line);
          SkipBlank();
        }
        if (Peek() == ',' || Peek() == close) {
          ev_->Scalar("", line_);
        } else {
          FlowNode(depth + 1);
        }
        SkipBlank();
        if (AtEnd()) not_closed();
        if (Peek() == close) break;
        if (Peek() != ',') {
          Fail(std::string("expected ',' or '") + close + "', found " + Excerpt(RestOfLine()));
        }
        ++p_;
      }
      ++p_;  // the closing bracket
      ev_->End(line_);
      return;
    }
    if (AtEnd()) Fail("the file ends where a value was expected");
    CheckScalarStart();
    const std::size_t line = line_;
    if (c == '"' || c == '\'') {
      ev_->Scalar(Quoted(), line);
      return;
    }
    const std::size_t start = p_;
    while (!AtEnd() && Peek() != '\n' && Peek() != ',' && Peek() != '}' && Peek() != ']' &&
           !(Peek() == '#' && p_ > start && IsInlineSpace(t_[p_ - 1]))) {
      ++p_;
    }
    std::size_t end = p_;
    while (end > start && IsInlineSpace(t_[end - 1]))
      --end;
    if (end == start) Fail("expected a value, found " + Excerpt(RestOfLine()));
    ev_->Scalar(t_.substr(start, end - start), line);
  }

  /// A key in a flow mapping: quoted, or plain up to ':' (OpenCV writes {nodeId:1, ...}).
  std::string FlowKey() {
    if (Peek() == '"' || Peek() == '\'') return std::string(Quoted());
    const std::size_t start = p_;
    while (!AtEnd() && Peek() != ':' && Peek() != ',' && Peek() != '{' && Peek() != '}' &&
           Peek() != '[' && Peek() != ']' && Peek() != '\n' && Peek() != '#') {
      ++p_;
    }
    std::size_t end = p_;
    while (end > start && IsInlineSpace(t_[end - 1]))
      --end;
    if (end == start) Fail("empty key, found " + Excerpt(RestOfLine()));
    return std::string(t_.substr(start, end - start));
  }

  /// A single- or double-quoted scalar, unescaped; line breaks inside fold as YAML says.
  std::string_view Quoted() {
    const char quote = Peek();
    const std::size_t open_line = line_;
    ++p_;
    text_.clear();
    while (true) {
      if (AtEnd()) {
        Fail("the string opened at line " + std::to_string(open_line) + " is not closed");
      }
      const char c = Peek();
      if (c == quote) {
        if (quote == '\'' && Peek(1) == '\'') {
          text_ += '\'';
          p_ += 2;
          continue;
        }
        ++p_;
        return text_;
      }
      if (c == '\n') {
        Fold();
      } else if (c == '\\' && quote == '"') {
        Escape();
      } else {
        text_ += c;
        ++p_;
      }
    }
  }

  /// A line break inside a quoted scalar: a space, or one '\n' per empty line that follows.
  void Fold() {
    while (!text_.empty() && IsInlineSpace(text_.back()))
      text_.pop_back();
    Step();
    std::size_t empty_lines = 0;
    while (true) {
      SkipInlineSpace();
      if (AtEnd() || Peek() != '\n') break;
      Step();
      ++empty_lines;
    }
    text_.append(empty_lines == 0 ? 1 : empty_lines, empty_lines == 0 ? ' ' : '\n');
  }

  void Escape() {
    ++p_;  // the backslash
    if (AtEnd()) return;
    const char c = Peek();
    ++p_;
    switch (c) {
      case '0':
        text_ += '\0';
        return;
      case 'a':
        text_ += '\a';
        return;
      case 'b':
        text_ += '\b';
        return;
      case 't':
      case '\t':
        text_ += '\t';
        return;
      case 'n':
        text_ += '\n';
        return;
      case 'v':
        text_ += '\v';
        return;
      case 'f':
        text_ += '\f';
        return;
      case 'r':
        text_ += '\r';
        return;
      case 'e':
        text_ += '\x1b';
        return;
      case ' ':
      case '"':
      case '/':
      case '\\':
        text_ += c;
        return;
      case 'N':
        AppendUtf8(0x85, &text_);
        return;
      case '_':
        AppendUtf8(0xA0, &text_);
        return;
      case 'L':
        AppendUtf8(0x2028, &text_);
        return;
      case 'P':
        AppendUtf8(0x2029, &text_);
        return;
      case 'x':
        return Hex(2);
      case 'u':
        return Hex(4);
      case 'U':
        return Hex(8);
      case '\n':  // an escaped line break joins the lines
        --p_;
        Step();
        SkipInlineSpace();
        return;
      default:
        Fail("unknown escape " + Excerpt(std::string("\\") + c) + " in a double-quoted string");
    }
  }

  void Hex(int digits) {
    unsigned long cp = 0;
    for (int i = 0; i < digits; ++i) {
      const int d = HexDigit(Peek());
      if (d < 0) Fail("escape needs " + std::to_string(digits) + " hexadecimal digits");
      cp = cp * 16 + static_cast<unsigned long>(d);
      ++p_;
    }
    if (cp > 0x10FFFF) Fail("escape is not a Unicode code point");
    AppendUtf8(cp, &text_);
  }

  StorageEvents* ev_;
  std::string text_;  // the current quoted scalar
};

class XmlParser : Cursor {
 public:
  XmlParser(std::string_view text, const std::string& name, StorageEvents* events)
      : Cursor(text, name), ev_(events) {}

  void Document() {
    SkipMisc();
    if (AtEnd()) Fail("no root element");
    const std::size_t line = line_;
    bool empty = false;
    const std::string root = StartTag(&empty);
    if (root != "opencv_storage") {
      Fail("the root element is <" + Excerpt(root) + ">: an OpenCV XML file has <opencv_storage>");
    }
    if (empty) return;
    Content(root, line, 0, true);
    SkipMisc();
    if (!AtEnd()) Fail("unexpected text after </opencv_storage>");
  }

 private:
  void SkipSpace() {
    while (!AtEnd() && (IsInlineSpace(Peek()) || Peek() == '\n'))
      Step();
  }
  void SkipPast(std::string_view end, const char* what) {
    const std::size_t open_line = line_;
    while (!AtEnd() && !LooksAt(end))
      Step();
    if (AtEnd())
      Fail(std::string(what) + " opened at line " + std::to_string(open_line) + " is not closed");
    p_ += end.size();
  }
  /// Whitespace, comments, the XML declaration and processing instructions, a DOCTYPE.
  void SkipMisc() {
    while (true) {
      SkipSpace();
      if (LooksAt("<!--")) {
        SkipPast("-->", "the comment");
      } else if (LooksAt("<?")) {
        SkipPast("?>", "the declaration");
      } else if (LooksAt("<!DOCTYPE")) {
        SkipPast(">", "the DOCTYPE");
      } else {
        return;
      }
    }
  }

  static bool IsNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':';
  }

  /// <name attr="...">: returns the name; *empty when it was <name/>.
  std::string StartTag(bool* empty) {
    if (Peek() != '<') Fail("expected an element, found " + Excerpt(t_.substr(p_, 40)));
    ++p_;
    const std::size_t start = p_;
    while (IsNameChar(Peek()))
      ++p_;
    if (p_ == start) Fail("expected an element name, found " + Excerpt(t_.substr(p_, 40)));
    std::string name(t_.substr(start, p_ - start));
    while (true) {  // attributes (OpenCV's type_id) are skipped
      SkipSpace();
      if (AtEnd()) Fail("the tag <" + Excerpt(name) + "> is not closed");
      const char c = Peek();
      if (c == '>') {
        ++p_;
        *empty = false;
        return name;
      }
      if (c == '/' && Peek(1) == '>') {
        p_ += 2;
        *empty = true;
        return name;
      }
      if (c == '"' || c == '\'') {
        ++p_;
        while (!AtEnd() && Peek() != c)
          Step();
        if (AtEnd()) Fail("an attribute value of <" + Excerpt(name) + "> is not closed");
        ++p_;
      } else if (IsNameChar(c) || c == '=') {
        ++p_;
      } else {
        Fail("unexpected " + Excerpt(t_.substr(p_, 1)) + " in the tag <" + Excerpt(name) + ">");
      }
    }
  }

  /// What element `name` (opened at `open_line`) holds, up to and including its end tag.
  void Content(const std::string& name, std::size_t open_line, int depth, bool root) {
    enum class Kind { kUnknown, kMap, kSeq, kText } kind = root ? Kind::kMap : Kind::kUnknown;
    if (root) {
      Enter(depth);
      ev_->BeginMap(open_line);
    }
    std::string text;
    while (true) {
      if (kind != Kind::kText) SkipMisc();
      if (AtEnd()) {
        Fail("<" + Excerpt(name) + "> opened at line " + std::to_string(open_line) +
             " is not closed");
      }
      if (LooksAt("</")) break;
      if (LooksAt("<!--")) {
        SkipPast("-->", "the comment");
        continue;
      }
      if (Peek() == '<') {
        if (kind == Kind::kText) Fail("<" + Excerpt(name) + "> mixes text and elements");
        const std::size_t line = line_;
        bool empty = false;
        const std::string child = StartTag(&empty);
        const Kind child_kind = child == "_" ? Kind::kSeq : Kind::kMap;
        if (kind == Kind::kUnknown) {
          kind = child_kind;
          Enter(depth);
          if (kind == Kind::kMap) {
            ev_->BeginMap(open_line);
          } else {
            ev_->BeginSeq(open_line);
          }
        } else if (kind != child_kind) {
          Fail("<" + Excerpt(name) + "> mixes <_> items and named elements");
        }
        if (kind == Kind::kMap) ev_->Key(child, line);
        if (empty) {
          ev_->Scalar("", line);
        } else {
          Content(child, line, depth + 1, false);
        }
        continue;
      }
      kind = Kind::kText;
      Text(&text);
    }
    p_ += 2;
    const std::size_t start = p_;
    while (IsNameChar(Peek()))
      ++p_;
    const std::string_view closing = t_.substr(start, p_ - start);
    SkipSpace();
    if (Peek() != '>' || closing != name) {
      Fail("</" + Excerpt(closing) + "> does not close <" + Excerpt(name) + "> (line " +
           std::to_string(open_line) + ")");
    }
    ++p_;
    if (kind == Kind::kMap || kind == Kind::kSeq) {
      ev_->End(line_);
    } else {
      ev_->Scalar(Unquoted(text), open_line);
    }
  }

  /// Character data up to the next '<', entities decoded.
  void Text(std::string* text) {
    while (!AtEnd() && Peek() != '<') {
      if (Peek() != '&') {
        *text += Peek();
        Step();
        continue;
      }
      const std::size_t semicolon = t_.find(';', p_);
      if (semicolon == std::string_view::npos || semicolon - p_ > 12) {
        Fail("'&' that starts no entity (write &amp;)");
      }
      const std::string_view entity = t_.substr(p_ + 1, semicolon - p_ - 1);
      if (entity == "lt") {
        *text += '<';
      } else if (entity == "gt") {
        *text += '>';
      } else if (entity == "amp") {
        *text += '&';
      } else if (entity == "quot") {
        *text += '"';
      } else if (entity == "apos") {
        *text += '\'';
      } else if (entity.size() >= 2 && entity[0] == '#') {
        const bool hex = entity[1] == 'x';
        unsigned long cp = 0;
        if (entity.size() == (hex ? 2U : 1U)) Fail("empty character reference");
        for (std::size_t i = hex ? 2 : 1; i < entity.size(); ++i) {
          const int d = hex ? HexDigit(entity[i])
                            : (entity[i] >= '0' && entity[i] <= '9' ? entity[i] - '0' : -1);
          if (d < 0 || cp > 0x10FFFF) Fail("bad character reference &" + Excerpt(entity) + ";");
          cp = cp * (hex ? 16 : 10) + static_cast<unsigned long>(d);
        }
        if (cp > 0x10FFFF) Fail("bad character reference &" + Excerpt(entity) + ";");
        AppendUtf8(cp, text);
      } else {
        Fail("unknown entity &" + Excerpt(entity) + ";");
      }
      p_ = semicolon + 1;
    }
  }

  /// OpenCV quotes strings with spaces: "212 176 ...".
  static std::string_view Unquoted(std::string_view text) {
    while (!text.empty() && (IsInlineSpace(text.front()) || text.front() == '\n'))
      text.remove_prefix(1);
    while (!text.empty() && (IsInlineSpace(text.back()) || text.back() == '\n'))
      text.remove_suffix(1);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      text = text.substr(1, text.size() - 2);
    }
    return text;
  }

  StorageEvents* ev_;
};

}  // namespace

void ParseYamlEvents(std::string_view text, const std::string& name, StorageEvents* events) {
  CheckTextBytes(text, name);
  YamlParser(text, name, events).Document();
}

void ParseXmlEvents(std::string_view text, const std::string& name, StorageEvents* events) {
  CheckTextBytes(text, name);
  XmlParser(text, name, events).Document();
}

}  // namespace furrow::vocab

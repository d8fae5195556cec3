// The table-driven YAML reader and writer behind ParseInto / EmitYaml / KeyDocs.
#include "furrow/config/field_table.hpp"

#include <map>
#include <set>

#include "yaml_util.hpp"

namespace furrow::config {
namespace {

std::string Join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const std::string& p : parts)
    out += (out.empty() ? "" : sep) + p;
  return out;
}

std::string Quote(const std::string& s) {
  static const char* kHex = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

bool IsKeyComponent(const std::string& s) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

/// Every proper prefix of a dotted key: "a.b.c" -> "a", "a.b".
std::vector<std::string> Prefixes(const std::string& key) {
  std::vector<std::string> out;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1)) {
    out.push_back(key.substr(0, dot));
  }
  return out;
}

/// Walks a YAML mapping against the specs, collecting checked values in file order.
class Reader {
 public:
  Reader(const std::string& source, const std::vector<FieldSpec>& specs)
      : source_(source), specs_(specs) {
    for (std::size_t i = 0; i < specs.size(); ++i) {
      index_[specs[i].key] = i;
      candidates_.push_back(specs[i].key);
      for (const std::string& p : Prefixes(specs[i].key))
        sections_.insert(p);
      if (specs[i].key.find('.') == std::string::npos) sections_only_at_top_ = false;
    }
    candidates_.insert(candidates_.end(), sections_.begin(), sections_.end());
  }

  void Walk(const YAML::Node& map, const std::string& prefix) {
    std::set<std::string> seen;
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) {
        throw ConfigError(source_, Location(prefix), "keys must be plain names");
      }
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      if (!seen.insert(kv.first.Scalar()).second) {
        throw ConfigError(source_, Location(key), "given twice");
      }
      if (const auto it = index_.find(key); it != index_.end()) {
        values_.emplace_back(it->second, Read(specs_[it->second], kv.second));
      } else if (sections_.count(key) != 0) {
        if (kv.second.IsNull()) continue;
        if (!kv.second.IsMap()) {
          throw ConfigError(source_, Location(key),
                            "is a section: expected a mapping of keys, got " + Describe(kv.second));
        }
        Walk(kv.second, key);
      } else {
        const bool section = prefix.empty() && sections_only_at_top_;
        throw ConfigError(source_, (section ? "section " : "key ") + key,
                          std::string(section ? "unknown section" : "unknown key") +
                              detail::DidYouMean(key, candidates_));
      }
    }
  }

  std::vector<std::pair<std::size_t, Value>> TakeValues() { return std::move(values_); }

 private:
  static std::string Location(const std::string& key) {
    if (key.empty()) return "";
    return (key.find('.') == std::string::npos ? "section " : "key ") + key;
  }

  static std::string Describe(const YAML::Node& node) { return detail::Describe(node); }

  Value Read(const FieldSpec& spec, const YAML::Node& node) const {
    std::string reason;
    Value value;
    if (spec.kind == FieldKind::kDouble) {
      double v = 0.0;
      reason = detail::ReadDouble(node, &v);
      value = v;
      if (reason.empty()) reason = CheckRange(spec, v, node);
    } else if (spec.kind == FieldKind::kInt) {
      int v = 0;
      reason = detail::ReadInt(node, &v);
      value = v;
      if (reason.empty()) reason = CheckRange(spec, v, node);
    } else if (spec.kind == FieldKind::kBool) {
      bool v = false;
      reason = detail::ReadBool(node, &v);
      value = v;
    } else {
      std::string v;
      reason = detail::ReadString(node, &v);
      if (reason.empty() && spec.kind == FieldKind::kEnum) reason = CheckChoice(spec, v);
      value = v;
    }
    if (!reason.empty()) throw ConfigError(source_, "key " + spec.key, reason);
    return value;
  }

  static std::string CheckRange(const FieldSpec& spec, double v, const YAML::Node& node) {
    if (spec.range.Contains(v)) return "";
    return "value " + node.Scalar() + " is out of range (allowed: " + spec.range.ToString() + ")";
  }

  static std::string CheckChoice(const FieldSpec& spec, const std::string& v) {
    for (const std::string& c : spec.choices) {
      if (c == v) return "";
    }
    return "unknown value " + v + detail::DidYouMean(v, spec.choices) +
           "; allowed: " + Join(spec.choices, ", ");
  }

  const std::string& source_;
  const std::vector<FieldSpec>& specs_;
  std::map<std::string, std::size_t> index_;
  std::set<std::string> sections_;
  std::vector<std::string> candidates_;
  bool sections_only_at_top_ = true;
  std::vector<std::pair<std::size_t, Value>> values_;
};

struct EmitItem {
  std::string rest;  ///< key below the current level
  std::size_t index;
};

std::string Comment(const FieldSpec& spec) {
  const std::string unit = spec.unit == "-" ? "" : spec.unit + "; ";
  return "  # " + spec.doc + " (" + unit + "range " + spec.RangeText() + ")";
}

void EmitLevel(const std::vector<EmitItem>& items, int indent, const std::vector<FieldSpec>& specs,
               const std::vector<Value>& values, std::string* out) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<EmitItem>> groups;
  for (const EmitItem& item : items) {
    const std::size_t dot = item.rest.find('.');
    const std::string head = item.rest.substr(0, dot);
    if (groups.count(head) == 0) order.push_back(head);
    groups[head].push_back({dot == std::string::npos ? "" : item.rest.substr(dot + 1), item.index});
  }
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const std::string& head : order) {
    const std::vector<EmitItem>& group = groups[head];
    if (group.size() == 1 && group[0].rest.empty()) {
      const FieldSpec& spec = specs[group[0].index];
      *out += pad + head + ": " + detail::FormatValue(spec, values[group[0].index]) +
              Comment(spec) + "\n";
    } else {
      *out += pad + head + ":\n";
      EmitLevel(group, indent + 2, specs, values, out);
    }
  }
}

}  // namespace

namespace detail {

void CheckTable(const std::vector<FieldSpec>& specs) {
  std::set<std::string> keys;
  for (const FieldSpec& s : specs) {
    FURROW_CHECK(keys.insert(s.key).second, "config key listed twice: " + s.key);
  }
  for (const FieldSpec& s : specs) {
    std::size_t start = 0;
    for (const std::string& p : Prefixes(s.key)) {
      FURROW_CHECK(keys.count(p) == 0, "config key " + p + " is also a section of " + s.key);
      FURROW_CHECK(IsKeyComponent(p.substr(start)), "bad config key: " + s.key);
      start = p.size() + 1;
    }
    FURROW_CHECK(IsKeyComponent(s.key.substr(start)), "bad config key: " + s.key);
    FURROW_CHECK(!s.doc.empty() && s.doc.find_first_of("|\n") == std::string::npos,
                 "config key needs a one-line doc without '|': " + s.key);
    FURROW_CHECK(!s.unit.empty() && s.unit.find_first_of("|\n") == std::string::npos,
                 "config key needs a unit ('-' when none): " + s.key);
    FURROW_CHECK(s.kind != FieldKind::kEnum || !s.choices.empty(),
                 "enum config key without names: " + s.key);
    for (const std::string& c : s.choices) {
      FURROW_CHECK(IsKeyComponent(c) && c != "null", "bad enum name for " + s.key + ": " + c);
    }
  }
}

std::vector<std::pair<std::size_t, Value>> ParseValues(const std::string& yaml_text,
                                                       const std::string& source,
                                                       const std::vector<FieldSpec>& specs) {
  CheckTable(specs);
  const YAML::Node root = ParseYaml(yaml_text, source);
  if (root.IsNull()) return {};
  if (!root.IsMap()) {
    throw ConfigError(source, "", "expected a mapping of sections, got " + Describe(root));
  }
  Reader reader(source, specs);
  reader.Walk(root, "");
  return reader.TakeValues();
}

std::string EmitYaml(const std::vector<FieldSpec>& specs, const std::vector<Value>& values) {
  CheckTable(specs);
  FURROW_CHECK(specs.size() == values.size(), "one value per config key");
  std::vector<EmitItem> items;
  for (std::size_t i = 0; i < specs.size(); ++i)
    items.push_back({specs[i].key, i});
  std::string out;
  EmitLevel(items, 0, specs, values, &out);
  return out;
}

std::string FormatValue(const FieldSpec& spec, const Value& value) {
  switch (spec.kind) {
    case FieldKind::kDouble:
      FURROW_CHECK(std::holds_alternative<double>(value), "double value for " + spec.key);
      return FormatDouble(std::get<double>(value));
    case FieldKind::kInt:
      FURROW_CHECK(std::holds_alternative<int>(value), "int value for " + spec.key);
      return std::to_string(std::get<int>(value));
    case FieldKind::kBool:
      FURROW_CHECK(std::holds_alternative<bool>(value), "bool value for " + spec.key);
      return std::get<bool>(value) ? "true" : "false";
    case FieldKind::kString:
    case FieldKind::kEnum:
      break;
  }
  FURROW_CHECK(std::holds_alternative<std::string>(value), "string value for " + spec.key);
  const std::string& s = std::get<std::string>(value);
  return spec.kind == FieldKind::kEnum ? s : Quote(s);
}

}  // namespace detail
}  // namespace furrow::config

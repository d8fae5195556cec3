// The YAML side of the field descriptors (furrow/core/config_fields.hpp): every module declares
// its config struct's fields once (key, member, unit, valid range, one-line doc), beside the
// struct; here the same table drives YAML parsing, ToYaml and AllKeys (config/README.md).
// Defaults are read from a default-constructed struct, never written a second time.
// Tables nest: Section("dataset", &FurrowConfig::dataset, DatasetFields()) prefixes every key.
// No YAML here: the parser behind ParseInto lives in config/src.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "furrow/core/config_fields.hpp"

namespace furrow::config {

/// Documentation of one key, as AllKeys() returns it and config/README.md lists it.
struct KeyDoc {
  std::string key;            ///< full dotted key, e.g. "dataset.max_pair_dt_s"
  std::string type;           ///< "double", "int", "bool", "string" or "enum"
  std::string default_value;  ///< default as written in YAML (from a default-constructed struct)
  std::string unit;           ///< "s", "m", "px", ...; "-" when dimensionless
  std::string range;          ///< allowed values: "[0, 1]", "> 0", "any", "a, b, c"
  std::string doc;            ///< one line
};

namespace detail {
/// Checks a table is well formed (unique lowercase dotted keys, no key both a field and a
/// section, a doc on each, choices for enums); a bad table is a bug (InternalError).
void CheckTable(const std::vector<FieldSpec>& specs);
/// Reads YAML text against the specs: (index into specs, checked value) in file order.
/// Throws InputError (unreadable YAML, with line) or ConfigError (unknown key or section, wrong
/// type, non-finite or out-of-range value), naming `source` and the key.
std::vector<std::pair<std::size_t, Value>> ParseValues(const std::string& yaml_text,
                                                       const std::string& source,
                                                       const std::vector<FieldSpec>& specs);
/// YAML text of every field, nested by key, each with a comment giving unit, range and doc.
std::string EmitYaml(const std::vector<FieldSpec>& specs, const std::vector<Value>& values);
/// A value as written in YAML: shortest round-trip doubles, quoted strings, bare enum names.
std::string FormatValue(const FieldSpec& spec, const Value& value);

template <typename Root>
std::vector<FieldSpec> Specs(const std::vector<Field<Root>>& fields) {
  std::vector<FieldSpec> specs;
  for (const auto& f : fields)
    specs.push_back(f.spec);
  return specs;
}
}  // namespace detail

/// Fills `out` (which holds the defaults, or whatever the caller started from) from YAML text.
template <typename Root>
void ParseInto(const std::string& yaml_text, const std::string& source,
               const std::vector<Field<Root>>& fields, Root* out) {
  for (const auto& [index, value] : detail::ParseValues(yaml_text, source, detail::Specs(fields))) {
    fields[index].set(*out, value);
  }
}

/// YAML text of every field of `config`.
template <typename Root>
std::string EmitYaml(const std::vector<Field<Root>>& fields, const Root& config) {
  std::vector<Value> values;
  for (const auto& f : fields)
    values.push_back(f.get(config));
  return detail::EmitYaml(detail::Specs(fields), values);
}

/// Documentation of every field, defaults from a default-constructed Root.
template <typename Root>
std::vector<KeyDoc> KeyDocs(const std::vector<Field<Root>>& fields) {
  const Root defaults{};
  std::vector<KeyDoc> docs;
  for (const auto& f : fields) {
    const FieldSpec& s = f.spec;
    docs.push_back({s.key, KindName(s.kind), detail::FormatValue(s, f.get(defaults)), s.unit,
                    s.RangeText(), s.doc});
  }
  return docs;
}

}  // namespace furrow::config

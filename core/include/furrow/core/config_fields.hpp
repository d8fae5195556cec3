// Field descriptors: each module describes its config structs here, once, field by field (YAML
// key, member, unit, valid range, one-line doc), beside the struct, e.g. frontend::OrbFields().
// config/ derives from them the YAML reader, the unknown-key and range checks, ToYaml and the
// config/README.md table. Defaults are read from a default-constructed struct, never restated.
// Tables nest: Section("orb", &FrontendConfig::orb, OrbFields()) prefixes every key with "orb.".
// No YAML here (and no dependency on config/): this is plain data and std::function.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/core/errors.hpp"

namespace furrow {

/// Allowed values of a numeric field: an interval; an infinite end is unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< true: lo itself is not allowed
  bool hi_open = false;  ///< true: hi itself is not allowed

  static Range Any() { return {}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static Range Closed(double lo, double hi) { return {lo, hi}; }
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }
  bool Contains(double v) const;
  /// "any", "> 0", ">= 1", "< 5", "[0, 1]", "(0, 1]".
  std::string ToString() const;
};

enum class FieldKind { kDouble, kInt, kBool, kString, kEnum };
/// "double", "int", "bool", "string", "enum".
std::string KindName(FieldKind kind);

/// A value moving between a file and a struct. Enums travel as their names (std::string).
using Value = std::variant<double, int, bool, std::string>;

/// What a field is, without access to a struct: enough to parse, check and document it.
struct FieldSpec {
  std::string key;  ///< dotted key relative to the table's struct
  FieldKind kind = FieldKind::kDouble;
  std::string unit = "-";            ///< unit of numeric fields; "-" when dimensionless
  Range range;                       ///< numeric kinds only
  std::vector<std::string> choices;  ///< enum kinds only: the accepted names
  std::string doc;                   ///< one line

  /// Range as documented: Range::ToString for numbers, the names for enums.
  std::string RangeText() const;
};

/// One field of config struct S: its spec and how to read and write it.
template <typename S>
struct Field {
  FieldSpec spec;
  std::function<Value(const S&)> get;
  std::function<void(S&, const Value&)> set;  ///< value already checked against spec
};

/// A double member: NumberField("gt_max_dt_s", &C::gt_max_dt_s, "s", Range::AtLeast(0), "doc").
template <typename S>
Field<S> NumberField(std::string key, double S::*m, std::string unit, Range range,
                     std::string doc) {
  return {{std::move(key), FieldKind::kDouble, std::move(unit), range, {}, std::move(doc)},
          [m](const S& s) { return Value(s.*m); },
          [m](S& s, const Value& v) { s.*m = std::get<double>(v); }};
}

/// An int member.
template <typename S>
Field<S> NumberField(std::string key, int S::*m, std::string unit, Range range, std::string doc) {
  return {{std::move(key), FieldKind::kInt, std::move(unit), range, {}, std::move(doc)},
          [m](const S& s) { return Value(s.*m); },
          [m](S& s, const Value& v) { s.*m = std::get<int>(v); }};
}

template <typename S>
Field<S> FlagField(std::string key, bool S::*m, std::string doc) {
  return {{std::move(key), FieldKind::kBool, "-", {}, {}, std::move(doc)},
          [m](const S& s) { return Value(s.*m); },
          [m](S& s, const Value& v) { s.*m = std::get<bool>(v); }};
}

template <typename S>
Field<S> TextField(std::string key, std::string S::*m, std::string doc) {
  return {{std::move(key), FieldKind::kString, "-", {}, {}, std::move(doc)},
          [m](const S& s) { return Value(s.*m); },
          [m](S& s, const Value& v) { s.*m = std::get<std::string>(v); }};
}

/// An enum member, written as one of the names of the enum's table (enum_names.hpp).
template <typename S, typename E, std::size_t N>
Field<S> ChoiceField(std::string key, E S::*m, const EnumName<E> (&names)[N], std::string doc) {
  const std::vector<EnumName<E>> table(names, names + N);
  auto get = [m, table](const S& s) {
    for (const EnumName<E>& row : table) {
      if (row.value == s.*m) return Value(std::string(row.name));
    }
    FailCheck("enum name", __FILE__, __LINE__, "enum value without a name in its table");
  };
  auto set = [m, table](S& s, const Value& v) {
    for (const EnumName<E>& row : table) {
      if (std::get<std::string>(v) == row.name) s.*m = row.value;
    }
  };
  return {{std::move(key), FieldKind::kEnum, "-", {}, NameList(names), std::move(doc)}, get, set};
}

/// The fields of a member struct, as fields of the enclosing struct, keys prefixed `name.`.
template <typename Root, typename S>
std::vector<Field<Root>> Section(const std::string& name, S Root::*member,
                                 const std::vector<Field<S>>& fields) {
  std::vector<Field<Root>> out;
  for (const Field<S>& f : fields) {
    FieldSpec spec = f.spec;
    spec.key = name + "." + spec.key;
    out.push_back({std::move(spec), [member, g = f.get](const Root& r) { return g(r.*member); },
                   [member, s = f.set](Root& r, const Value& v) { s(r.*member, v); }});
  }
  return out;
}

/// Concatenates tables (e.g. one Section per member struct).
template <typename Root>
std::vector<Field<Root>> Concat(std::vector<std::vector<Field<Root>>> tables) {
  std::vector<Field<Root>> out;
  for (auto& t : tables) {
    for (auto& f : t)
      out.push_back(std::move(f));
  }
  return out;
}

}  // namespace furrow

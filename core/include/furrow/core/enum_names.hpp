// Names of an enum's values, written once, beside the enum, as one table:
//   inline constexpr EnumName<Mode> kModeNames[] = {{Mode::kFast, "fast"}, {Mode::kSlow, "slow"}};
// The same table gives a value's name (NameOf), parses a name (EnumFromName: std::nullopt when
// unknown, the caller reports it in its own terms), lists the names for help and error messages
// (NameList), and makes the enum's config field (config_fields.hpp ChoiceField).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "furrow/core/errors.hpp"

namespace furrow {

/// One row of an enum's name table.
template <typename E>
struct EnumName {
  E value;
  const char* name;  ///< a string literal
};

/// The value named `text` (exact, case-sensitive match); std::nullopt when no row has it.
template <typename E, std::size_t N>
std::optional<E> EnumFromName(const EnumName<E> (&table)[N], std::string_view text) {
  for (const EnumName<E>& row : table) {
    if (text == row.name) return row.value;
  }
  return std::nullopt;
}

/// The name of `value`; a value missing from its table is a bug (InternalError).
template <typename E, std::size_t N>
const char* NameOf(const EnumName<E> (&table)[N], E value) {
  for (const EnumName<E>& row : table) {
    if (row.value == value) return row.name;
  }
  FailCheck("NameOf", __FILE__, __LINE__, "enum value without a name in its table");
}

/// Every name, in table order.
template <typename E, std::size_t N>
std::vector<std::string> NameList(const EnumName<E> (&table)[N]) {
  std::vector<std::string> names;
  for (const EnumName<E>& row : table)
    names.emplace_back(row.name);
  return names;
}

}  // namespace furrow

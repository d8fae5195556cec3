// The field table of FurrowConfig. To add a key: add the member to the module's config struct
// and one NumberField/FlagField/... line to the module's *Fields() function beside it. To add a
// module's config: make its struct a member of FurrowConfig (furrow_config.hpp), declare its
// fields function in the module and list its Section in FurrowTable() (tables.cpp). Parsing,
// ToYaml, AllKeys and the README test follow from the table.
#pragma once

#include <vector>

#include "furrow/config/field_table.hpp"
#include "furrow/config/furrow_config.hpp"

namespace furrow::config {

/// Every key of every section, in README order.
std::vector<Field<FurrowConfig>> FurrowTable();

/// A constraint between two keys: `lesser` below `greater` (or at most it, when not strict).
struct Ordering {
  const char* lesser;
  const char* greater;
  bool strict;
};
/// The cross-key constraints ParseConfig checks after the ranges (config/README.md lists them).
std::vector<Ordering> FurrowOrderings();

}  // namespace furrow::config

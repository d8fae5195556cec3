// The two primitives every JSON output of furrow is built from (`furrow eval`, `pgo`, `loops`):
// a quoted, escaped string and a number in the shortest form that reads back to the same double.
#pragma once

#include <string>

namespace furrow {

/// `value` in quotes with JSON escapes (quote, backslash, control characters as \u00XX).
std::string JsonQuote(const std::string& value);

/// Shortest form that reads back to the same double; "null" when not finite.
std::string JsonNumber(double value);

}  // namespace furrow

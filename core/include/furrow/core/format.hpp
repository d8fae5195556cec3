// Numbers as text, for every table, CSV, report and message furrow writes: a fixed number of
// decimals (printf's %.*f), significant digits (%.*g), and the shortest form that reads back to
// the same double.
#pragma once

#include <string>

namespace furrow {

/// printf's "%.*f": `digits` decimals ("nan", "inf" when not finite).
std::string Fixed(double value, int digits);

/// printf's "%.*g": `digits` significant digits ("1e+06", "0.25").
std::string General(double value, int digits);

/// Shortest form that reads back to the same double (std::to_chars): "0.1", "1e+20", "inf".
std::string Shortest(double value);

}  // namespace furrow

// Checks of numeric options. CLI11's PositiveNumber, NonNegativeNumber and Range compare, and
// every comparison with NaN is false: they let "nan" through (and "inf" through PositiveNumber).
// These take a finite number first, then the range; a bad value is a parse error naming the
// option (main prints one line and exits 2).
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "furrow/core/excerpt.hpp"
#include "furrow/core/format.hpp"

namespace furrow::apps::cli {

/// A finite number in [lo, hi], or in (lo, hi] when `above_lo` (hi = the largest double: no
/// upper bound).
inline CLI::Validator FiniteIn(double lo, double hi, bool above_lo = false) {
  const bool unbounded = hi == std::numeric_limits<double>::max();
  const std::string range = unbounded ? (above_lo ? "> " : ">= ") + General(lo, 6)
                                      : "in " + std::string(above_lo ? "(" : "[") + General(lo, 6) +
                                            ", " + General(hi, 6) + "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value))
          return "'" + Excerpt(text) + "' is not a number";
        if (!std::isfinite(value)) return "must be a finite number, got '" + Excerpt(text) + "'";
        if (value < lo || value > hi || (above_lo && value == lo)) {
          return "must be " + range + ", got " + Excerpt(text);
        }
        return std::string();
      },
      "NUMBER " + range);
}

/// A finite number > 0, at most `hi`.
inline CLI::Validator FinitePositive(double hi = std::numeric_limits<double>::max()) {
  return FiniteIn(0.0, hi, true);
}

}  // namespace furrow::apps::cli

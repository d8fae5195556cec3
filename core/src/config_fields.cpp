// Text of ranges and kinds for the field descriptors (config_fields.hpp).
#include "furrow/core/config_fields.hpp"

#include <charconv>
#include <cmath>

namespace furrow {
namespace {

/// Shortest text that reads back to exactly `v`, without a ".0" (as in "[0, 1]").
std::string ShortestNumber(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, result.ptr);
}

std::string Join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const std::string& p : parts)
    out += (out.empty() ? "" : sep) + p;
  return out;
}

}  // namespace

bool Range::Contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::ToString() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return (lo_open ? "(" : "[") + ShortestNumber(lo) + ", " + ShortestNumber(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return (lo_open ? "> " : ">= ") + ShortestNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + ShortestNumber(hi);
  return "any";
}

std::string KindName(FieldKind kind) {
  switch (kind) {
    case FieldKind::kDouble:
      return "double";
    case FieldKind::kInt:
      return "int";
    case FieldKind::kBool:
      return "bool";
    case FieldKind::kString:
      return "string";
    case FieldKind::kEnum:
      return "enum";
  }
  return "?";
}

std::string FieldSpec::RangeText() const {
  switch (kind) {
    case FieldKind::kDouble:
    case FieldKind::kInt:
      return range.ToString();
    case FieldKind::kBool:
      return "true, false";
    case FieldKind::kString:
      return "any";
    case FieldKind::kEnum:
      return Join(choices, ", ");
  }
  return "?";
}

}  // namespace furrow

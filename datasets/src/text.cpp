#include "text.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <system_error>

#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"

namespace furrow::datasets::detail {
namespace {

bool IsBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string Trim(const std::string& s) {
  std::size_t begin = 0, end = s.size();
  while (begin < end && IsBlank(s[begin]))
    ++begin;
  while (end > begin && IsBlank(s[end - 1]))
    --end;
  return s.substr(begin, end - begin);
}

/// Parses all of [begin, end) as a double; false when anything is left over.
bool ParseWhole(const char* begin, const char* end, double* value) {
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, *value);
  return result.ec == std::errc() && result.ptr == end && begin != end;
}

bool IsDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

}  // namespace

std::string LineLocation(int number) {
  return "line " + std::to_string(number);
}

std::vector<TextLine> ReadDataLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open file");
  std::vector<TextLine> lines;
  std::string raw;
  for (int number = 1; std::getline(in, raw); ++number) {
    const std::size_t hash = raw.find('#');
    const std::string text = Trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (!text.empty()) lines.push_back({number, text});
  }
  return lines;
}

std::vector<std::string> SplitFields(const std::string& text, char sep) {
  std::vector<std::string> fields;
  if (sep != ' ') {
    std::size_t start = 0;
    for (std::size_t pos; (pos = text.find(sep, start)) != std::string::npos; start = pos + 1) {
      fields.push_back(Trim(text.substr(start, pos - start)));
    }
    fields.push_back(Trim(text.substr(start)));
    return fields;
  }
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsBlank(text[i]))
      ++i;
    const std::size_t start = i;
    while (i < text.size() && !IsBlank(text[i]))
      ++i;
    if (i > start) fields.push_back(text.substr(start, i - start));
  }
  return fields;
}

double ParseNumber(const std::string& field, const std::string& file, int line,
                   const std::string& what) {
  double value = 0.0;
  if (!ParseWhole(field.data(), field.data() + field.size(), &value)) {
    throw InputError(file, LineLocation(line), what + " '" + Excerpt(field) + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw InputError(file, LineLocation(line), what + " '" + Excerpt(field) + "' is not finite");
  }
  return value;
}

double ParseNanoseconds(const std::string& field, const std::string& file, int line) {
  const std::size_t dot = field.find('.');
  const std::string whole = field.substr(0, dot);
  const std::string frac = dot == std::string::npos ? "" : field.substr(dot + 1);
  std::uint64_t ns = 0;
  const auto result = std::from_chars(whole.data(), whole.data() + whole.size(), ns);
  const bool plain =
      IsDigits(whole) && result.ec == std::errc() && (frac.empty() || IsDigits(frac));
  if (!plain) return ParseNumber(field, file, line, "stamp") * 1e-9;
  constexpr std::uint64_t kGiga = 1000000000ULL;
  const double sub_ns = frac.empty() ? 0.0 : ParseNumber("0." + frac, file, line, "stamp");
  return static_cast<double>(ns / kGiga) + (static_cast<double>(ns % kGiga) + sub_ns) * 1e-9;
}

std::optional<std::vector<double>> KeyNumbers(const std::vector<TextLine>& lines,
                                              const std::string& key, std::size_t count,
                                              const std::string& file) {
  for (const TextLine& line : lines) {
    const auto fields = SplitFields(line.text);
    if (fields.empty() || fields[0] != key + ":") continue;
    if (count != 0 && fields.size() != count + 1) {
      throw InputError(file, LineLocation(line.number),
                       key + " needs " + std::to_string(count) + " numbers, got " +
                           std::to_string(fields.size() - 1));
    }
    std::vector<double> values;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      values.push_back(
          ParseNumber(fields[i], file, line.number, key + "[" + std::to_string(i - 1) + "]"));
    }
    return values;
  }
  return std::nullopt;
}

std::string FormatNanoseconds(double t_s) {
  const double whole = std::floor(t_s);
  const long long frac_ns = std::llround((t_s - whole) * 1e9);
  const long long total = static_cast<long long>(whole) * 1000000000LL + frac_ns;
  return std::to_string(total);
}

}  // namespace furrow::datasets::detail

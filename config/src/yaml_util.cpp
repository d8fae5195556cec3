#include "yaml_util.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "furrow/core/errors.hpp"

namespace furrow::config::detail {
namespace {

/// A scalar written without quotes or an explicit string tag (only those can be numbers).
bool IsPlain(const YAML::Node& node) {
  return node.IsScalar() && node.Tag() == "?";
}

bool IsYamlNonFinite(const std::string& s) {
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == ".nan" || lower == ".inf" || lower == "nan" || lower == "inf" ||
         lower == "infinity";
}

/// from_chars does not take a leading '+'; YAML does.
std::string WithoutPlus(const std::string& s) {
  return (s.size() > 1 && s[0] == '+') ? s.substr(1) : s;
}

std::size_t Distance(const std::string& a, const std::string& b) {
  // Optimal string alignment: insertions, deletions, substitutions, adjacent transpositions.
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "", "is a directory, expected a YAML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "read error");
  return text.str();
}

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const std::string location =
        e.mark.is_null() ? std::string() : "line " + std::to_string(e.mark.line + 1);
    throw InputError(source, location, "invalid YAML: " + e.msg);
  }
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return IsPlain(node) ? node.Scalar() : "the quoted string \"" + node.Scalar() + "\"";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "no value";
}

std::string ReadDouble(const YAML::Node& node, double* out) {
  if (!IsPlain(node)) return "expected a number, got " + Describe(node);
  const std::string s = node.Scalar();
  if (IsYamlNonFinite(s)) return "expected a finite number, got " + s;
  const std::string digits = WithoutPlus(s);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) return "number out of the range of a double: " + s;
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return "expected a number, got " + s;
  }
  if (!std::isfinite(v)) return "expected a finite number, got " + s;
  *out = v;
  return "";
}

std::string ReadInt(const YAML::Node& node, int* out) {
  if (!IsPlain(node)) return "expected an integer, got " + Describe(node);
  const std::string s = node.Scalar();
  const std::string digits = WithoutPlus(s);
  const std::size_t first = digits.rfind('-', 0) == 0 ? 1 : 0;
  if (digits.size() > first + 1 && digits[first] == '0') {
    const std::size_t lead = std::min(digits.find_first_not_of('0', first), digits.size() - 1);
    return "integer " + s + " has a leading zero (decimal in YAML 1.2, octal in 1.1): write " +
           digits.substr(0, first) + digits.substr(lead);
  }
  int v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec == std::errc::result_out_of_range) return "integer out of the range of an int: " + s;
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    return "expected an integer, got " + s;
  }
  *out = v;
  return "";
}

std::string ReadBool(const YAML::Node& node, bool* out) {
  if (IsPlain(node)) {
    const std::string& s = node.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") {
      *out = true;
      return "";
    }
    if (s == "false" || s == "False" || s == "FALSE") {
      *out = false;
      return "";
    }
  }
  return "expected true or false, got " + Describe(node);
}

std::string ReadString(const YAML::Node& node, std::string* out) {
  if (!node.IsScalar()) return "expected a string, got " + Describe(node);
  *out = node.Scalar();
  return "";
}

std::string ReadDoubles(const YAML::Node& node, const std::vector<std::size_t>& sizes,
                        std::vector<double>* out) {
  std::string want;
  for (std::size_t n : sizes)
    want += (want.empty() ? "" : " or ") + std::to_string(n);
  if (!node.IsSequence()) return "expected a list of " + want + " numbers, got " + Describe(node);
  if (std::find(sizes.begin(), sizes.end(), node.size()) == sizes.end()) {
    return "expected a list of " + want + " numbers, got " + std::to_string(node.size());
  }
  std::vector<double> values(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string reason = ReadDouble(node[i], &values[i]);
    if (!reason.empty()) return "element " + std::to_string(i) + ": " + reason;
  }
  *out = std::move(values);
  return "";
}

std::string FormatNumber(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, result.ptr);
}

std::string FormatDouble(double v) {
  std::string s = FormatNumber(v);
  if (std::isfinite(v) && s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string Closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = Distance(word, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string best = Closest(word, candidates);
  return best.empty() ? "" : " (did you mean " + best + "?)";
}

}  // namespace furrow::config::detail

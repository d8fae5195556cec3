#include "furrow/config/config.hpp"

#include <variant>

#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"
#include "tables.hpp"
#include "yaml_util.hpp"

namespace furrow::config {
namespace {

double NumberOf(const std::vector<Field<FurrowConfig>>& table, const FurrowConfig& config,
                const std::string& key) {
  for (const Field<FurrowConfig>& f : table) {
    if (f.spec.key != key) continue;
    const Value v = f.get(config);
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const int* i = std::get_if<int>(&v)) return *i;
  }
  FailCheck("config ordering", __FILE__, __LINE__, "no numeric config key " + key);
}

/// Cross-key constraints, checked once every value is in its range: one line naming both keys.
void CheckOrderings(const FurrowConfig& config, const std::string& source) {
  const std::vector<Field<FurrowConfig>> table = FurrowTable();
  for (const Ordering& o : FurrowOrderings()) {
    const double a = NumberOf(table, config, o.lesser), b = NumberOf(table, config, o.greater);
    if (o.strict ? a < b : a <= b) continue;
    throw ConfigError(source, std::string("key ") + o.lesser,
                      "value " + Shortest(a) + " must be " +
                          (o.strict ? "less than " : "at most ") + o.greater + " (" + Shortest(b) +
                          ")");
  }
}

}  // namespace

FurrowConfig LoadConfig(const std::string& path) {
  return ParseConfig(detail::ReadTextFile(path), path);
}

FurrowConfig ParseConfig(const std::string& yaml_text, const std::string& source) {
  FurrowConfig config;
  ParseInto(yaml_text, source, FurrowTable(), &config);
  CheckOrderings(config, source);
  return config;
}

std::string ToYaml(const FurrowConfig& config) {
  return "# furrow configuration: every key with its effective value (see config/README.md).\n" +
         EmitYaml(FurrowTable(), config);
}

std::vector<KeyDoc> AllKeys() {
  return KeyDocs(FurrowTable());
}

}  // namespace furrow::config

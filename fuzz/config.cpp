// Fuzz target: the config YAML reader (config::ParseConfig: every module's section, from the
// field descriptors). An accepted config must print (ToYaml) as YAML that reads again.
#include "furrow/config/config.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  furrow::config::FurrowConfig config;
  try {
    config = furrow::config::ParseConfig(std::string(furrow::fuzz::Input(data, size)), "fuzz.yaml");
  } catch (const furrow::InputError&) {
    return 0;
  }
  furrow::config::ParseConfig(furrow::config::ToYaml(config), "fuzz-written.yaml");  // or finding
  return 0;
}

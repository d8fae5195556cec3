// Fuzz target: DBoW3's binary vocabulary reader (vocab::ParseDbow3). An accepted vocabulary must
// write back (FormatDbow3) to bytes that read again.
#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<furrow::vocab::Vocabulary> voc;
  try {
    voc.emplace(furrow::vocab::ParseDbow3(furrow::fuzz::Input(data, size), "fuzz.dbow3"));
  } catch (const furrow::InputError&) {
    return 0;
  }
  furrow::vocab::ParseDbow3(furrow::vocab::FormatDbow3(*voc), "fuzz-written.dbow3");  // or finding
  return 0;
}

// Fuzz target: the ORB-SLAM text vocabulary reader (vocab::ParseText). An accepted vocabulary
// must write back (FormatText) to text that reads again.
#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<furrow::vocab::Vocabulary> voc;
  try {
    voc.emplace(furrow::vocab::ParseText(furrow::fuzz::Input(data, size), "fuzz.txt"));
  } catch (const furrow::InputError&) {
    return 0;
  }
  furrow::vocab::ParseText(furrow::vocab::FormatText(*voc), "fuzz-written.txt");  // or finding
  return 0;
}

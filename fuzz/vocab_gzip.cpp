// Fuzz target: a gzip-compressed YAML vocabulary (vocab::ReadVocabulary of a .yml.gz file: zlib
// inflates it), the form ../shared/data/vocab/dbow2_small_voc.yml.gz has.
#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("vocab_gzip");
  const std::string path = folder.Write("voc.yml.gz", furrow::fuzz::Input(data, size));
  try {
    furrow::vocab::ReadVocabulary(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}

// Fuzz target: the DBoW2/DBoW3 YAML and XML vocabulary reader (vocab::ReadVocabulary of a .yml
// file: furrow's own YAML and OpenCV-XML parser, vocab/src/storage_text.hpp).
#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const furrow::fuzz::TempFolder folder("vocab_yaml");
  const std::string path = folder.Write("voc.yml", furrow::fuzz::Input(data, size));
  try {
    furrow::vocab::ReadVocabulary(path);
  } catch (const furrow::InputError&) {
  }
  return 0;
}

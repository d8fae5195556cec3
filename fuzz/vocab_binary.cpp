// Fuzz target: furrow's binary vocabulary reader (vocab::ParseBinary, .fvoc). A mutated file
// almost always fails the header checksum, so when it does the input is also read with the
// checksum made right, which takes the mutation into the tree checks. An accepted vocabulary
// must write back (FormatBinary) to bytes that read again.
#include <cstring>

#include "furrow/core/errors.hpp"
#include "furrow/vocab/io.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t kHeaderBytes = 64, kChecksumAt = 8, kHashedFrom = 16;

void Read(std::string_view bytes) {
  std::optional<furrow::vocab::Vocabulary> voc;
  try {
    voc.emplace(furrow::vocab::ParseBinary(bytes, "fuzz.fvoc"));
  } catch (const furrow::InputError&) {
    return;
  }
  furrow::vocab::ParseBinary(furrow::vocab::FormatBinary(*voc), "fuzz-written.fvoc");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = furrow::fuzz::Input(data, size);
  Read(input);
  if (size < kHeaderBytes || (size - kHashedFrom) % 8 != 0) return 0;
  std::string fixed(input);
  const std::uint64_t sum =
      furrow::vocab::Checksum64(fixed.data() + kHashedFrom, fixed.size() - kHashedFrom);
  std::uint64_t stored = 0;
  std::memcpy(&stored, fixed.data() + kChecksumAt, sizeof(stored));
  if (stored == sum) return 0;
  std::memcpy(fixed.data() + kChecksumAt, &sum, sizeof(sum));  // the format is little endian
  Read(fixed);
  return 0;
}

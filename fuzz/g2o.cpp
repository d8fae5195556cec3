// Fuzz target: the g2o reader (backend::ParseG2o). (A graph it accepts should also write back
// to text that reads again; that check waits for the reader to reject quaternions it cannot
// normalise: regressions/g2o/written_zero_quaternion.g2o.pending.)
#include <sstream>

#include "furrow/backend/g2o.hpp"
#include "furrow/core/errors.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    std::istringstream in{std::string(furrow::fuzz::Input(data, size))};
    furrow::backend::ParseG2o(in, "fuzz.g2o");
  } catch (const furrow::InputError&) {
  }
  return 0;
}

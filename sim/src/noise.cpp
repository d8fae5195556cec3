#include "noise.hpp"

namespace furrow::sim {

NoiseTable::NoiseTable(std::uint64_t seed)
    : v_(static_cast<std::size_t>(kStride) * static_cast<std::size_t>(kStride)) {
  const auto s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  for (int j = 0; j < kStride; ++j) {
    for (int i = 0; i < kStride; ++i) {
      const int cell = ((j & kMask) << kBits) + (i & kMask);  // lattice point (i, j) mod 256
      v_[static_cast<std::size_t>(j * kStride + i)] = 2.0f * Unit(Hash(s, cell, 0x51ab)) - 1.0f;
    }
  }
}

}  // namespace furrow::sim

// Deterministic randomness and band-limited procedural texture primitives. Everything is a pure
// function of (seed, coordinates): no generator state, so any pixel can be shaded by any thread
// in any order with bit-identical results.
//
// Anti-aliasing is analytic: a detail of size s seen with a pixel footprint w (metres on the
// surface) keeps its full contrast while w <= s/4 and is faded to its mean by w >= s/2 (Nyquist),
// so distant texture goes smooth instead of shimmering. Pulse trains are box-filtered exactly.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "vec.hpp"

namespace furrow::sim {

inline std::uint32_t Mix(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}

/// A 32-bit hash of a seed and up to three integer coordinates.
inline std::uint32_t Hash(std::uint32_t seed, std::int32_t a, std::int32_t b = 0,
                          std::int32_t c = 0) {
  std::uint32_t h = Mix(seed + 0x9e3779b9U);
  h = Mix(h ^ (static_cast<std::uint32_t>(a) * 0x85ebca77U));
  h = Mix(h ^ (static_cast<std::uint32_t>(b) * 0xc2b2ae3dU));
  return Mix(h ^ (static_cast<std::uint32_t>(c) * 0x27d4eb2fU));
}

/// A cheaper hash for lattice cells (one mixing round), for per-pixel texture lookups.
inline std::uint32_t CellHash(std::uint32_t seed, std::int32_t i, std::int32_t j) {
  return Mix(seed ^ (static_cast<std::uint32_t>(i) * 0x8da6b343U) ^
             (static_cast<std::uint32_t>(j) * 0xd8163841U));
}

/// Byte k (0..3) of a hash as a uniform number in [0, 1) (8 bits).
inline float ByteUnit(std::uint32_t h, int k) {
  return static_cast<float>((h >> (8 * k)) & 255u) * (1.0f / 256.0f);
}

/// Uniform in [0, 1) from a hash (24 bits).
inline float Unit(std::uint32_t h) {
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}
/// Uniform in [lo, hi) from a hash.
inline float Uniform(std::uint32_t h, float lo, float hi) {
  return lo + (hi - lo) * Unit(h);
}

/// A unit 2D direction (c, s) from a hash, without trigonometry (not exactly uniform in angle).
inline void RandomDirection(std::uint32_t h, float* c, float* s) {
  const float a = Unit(h) * 2.0f - 1.0f, b = Unit(Mix(h)) * 2.0f - 1.0f;
  const float n = std::sqrt(a * a + b * b) + 1e-6f;
  *c = a / n;
  *s = b / n;
}

/// Contrast weight of a detail of size `size` under a footprint `footprint` (same unit).
inline float Resolve(float footprint, float size) {
  return Saturate(2.0f - 4.0f * footprint / size);
}

/// Coverage of pulses [k*period, k*period + width) at x, box-filtered over `footprint`.
inline float FilteredPulses(float x, float period, float width, float footprint) {
  auto integral = [&](float s) {
    const float k = static_cast<float>(FloorInt(s / period));
    const float r = s - k * period;
    return k * width + (r < width ? r : width);
  };
  if (footprint < 1e-4f * period)
    return (x - static_cast<float>(FloorInt(x / period)) * period) < width ? 1.0f : 0.0f;
  const float h = 0.5f * footprint;
  return (integral(x + h) - integral(x - h)) / footprint;
}

/// Antialiased inside test for a signed distance (negative inside) with edge width `footprint`.
inline float Coverage(float signed_distance, float footprint) {
  return Saturate(0.5f - signed_distance / (footprint + 1e-6f));
}

/// Per-octave rotation (cos, sin) and offset, so octave lattices never align with each other or
/// with the crop rows.
struct OctaveFrame {
  float c, s, ox, oy;
};
inline constexpr OctaveFrame kOctaves[8] = {
    {0.8776f, 0.4794f, 17.3f, 91.1f},    {-0.4161f, 0.9093f, 53.7f, 7.9f},
    {0.5403f, -0.8415f, 131.9f, 44.2f},  {-0.9900f, 0.1411f, 71.5f, 201.3f},
    {0.2837f, 0.9589f, 5.1f, 163.7f},    {0.9602f, -0.2794f, 233.9f, 29.4f},
    {-0.6536f, -0.7568f, 97.2f, 117.8f}, {0.7539f, 0.6570f, 181.4f, 251.6f},
};

/// A seeded 256 x 256 table of lattice values for value noise (shared read-only), stored with
/// row and column 0 repeated after the last so that a cell's four corners need no wrapping.
class NoiseTable {
 public:
  explicit NoiseTable(std::uint64_t seed);

  /// Smooth value noise with unit lattice spacing, in [-1, 1]; periodic over 256 cells.
  float Value(float x, float y) const {
    const int ix = FloorInt(x), iy = FloorInt(y);
    const float sx = Smooth(x - static_cast<float>(ix)), sy = Smooth(y - static_cast<float>(iy));
    const float* p = &v_[static_cast<std::size_t>((iy & kMask) * kStride + (ix & kMask))];
    const float a = p[0], b = p[1], c = p[kStride], d = p[kStride + 1];
    return a + (b - a) * sx + (c - a) * sy + (a - b - c + d) * sx * sy;
  }

  /// Irregular sharp-edged patches of feature size `size` (m): the sets {noise > t} and
  /// {noise < t} of one value-noise lookup, their edges antialiased over the footprint and
  /// faded to their mean coverage as the patches get smaller than the footprint. `frame` (0-7)
  /// rotates the lattice.
  struct Patches {
    float v = 0.0f, edge = 0.0f, contrast = 0.0f;
    float Above(float t) const {
      return Lerp(Saturate(0.5f - 0.75f * t), Saturate(0.5f + (v - t) * edge), contrast);
    }
    float Below(float t) const {
      return Lerp(Saturate(0.5f + 0.75f * t), Saturate(0.5f - (v - t) * edge), contrast);
    }
  };
  Patches Speckles(float x, float y, float size, float footprint, int frame) const {
    Patches p;
    p.contrast = Saturate(2.0f - 2.0f * footprint / size);
    if (p.contrast <= 0.0f) return p;
    const OctaveFrame& f = kOctaves[frame & 7];
    const float inv = 1.0f / size;
    p.v = Value((f.c * x - f.s * y) * inv + f.ox, (f.s * x + f.c * y) * inv + f.oy);
    p.edge = 1.0f / (2.5f * footprint * inv + 1e-4f);
    return p;
  }

  /// Fractal sum of `octaves` value-noise octaves, the first with lattice period `period` (m),
  /// each next one half the period and `gain` times the amplitude, each rotated so the lattices
  /// never line up. Octaves finer than the footprint allows are faded out (Resolve). ~[-1, 1].
  /// Inline so that the normalisation folds to a constant at each call site.
  float Fbm(float x, float y, float footprint, float period, int octaves, float gain) const {
    float total = 0.0f, g = 1.0f;
    for (int k = 0; k < octaves; ++k)
      total += g, g *= gain;
    float sum = 0.0f, amp = 1.0f, freq = 1.0f / period;
    for (int k = 0; k < octaves; ++k) {  // coarse to fine, until the footprint hides the octave
      const float w = Saturate(2.0f - 4.0f * footprint * freq);  // Resolve(footprint, period_k)
      if (w <= 0.0f) break;
      const OctaveFrame& f = kOctaves[k & 7];
      sum += amp * w * Value((f.c * x - f.s * y) * freq + f.ox, (f.s * x + f.c * y) * freq + f.oy);
      amp *= gain;
      freq *= 2.0f;
    }
    return sum / total;
  }

 private:
  static constexpr int kBits = 8;
  static constexpr int kMask = (1 << kBits) - 1;
  static constexpr int kStride = (1 << kBits) + 1;  ///< row length of v_
  std::vector<float> v_;
};

}  // namespace furrow::sim

#include "ground.hpp"

#include <algorithm>
#include <cmath>

namespace furrow::sim {
namespace {

/// Scattered elliptical blobs (stones, clods, tufts) on a jittered grid: at most one per cell of
/// size `cell` (m), present with probability `density`, radius in [r_min, r_max] m, albedo in
/// [a_lo, a_hi]; with `relief` they are shaded as lumps lit from one side, with a cast shadow.
struct StoneLayer {
  float cell, density, r_min, r_max, a_lo, a_hi;
  std::uint32_t salt;
  bool relief;
  float inv_cell, mean_albedo, coverage;  // derived
};

constexpr StoneLayer Layer(float cell, float density, float r_min, float r_max, float a_lo,
                           float a_hi, std::uint32_t salt, bool relief = true) {
  const float r = 0.5f * (r_min + r_max);
  return {cell,
          density,
          r_min,
          r_max,
          a_lo,
          a_hi,
          salt,
          relief,
          1.0f / cell,
          0.5f * (a_lo + a_hi),
          density * kPiF * 0.78f * r * r / (cell * cell)};
}

constexpr StoneLayer kFineStones = Layer(0.07f, 0.45f, 0.005f, 0.016f, 0.52f, 0.78f, 0x1001);
constexpr StoneLayer kClods = Layer(0.1f, 0.7f, 0.015f, 0.045f, 0.2f, 0.44f, 0x1008, false);
constexpr StoneLayer kCoarseStones = Layer(0.45f, 0.35f, 0.025f, 0.075f, 0.45f, 0.72f, 0x1002);
constexpr StoneLayer kGrassTufts = Layer(0.05f, 0.5f, 0.006f, 0.018f, 0.2f, 0.34f, 0x1003, false);
constexpr StoneLayer kPebbles = Layer(0.045f, 0.6f, 0.005f, 0.018f, 0.3f, 0.85f, 0x1005);
constexpr StoneLayer kLitter = Layer(0.12f, 0.4f, 0.012f, 0.035f, 0.15f, 0.5f, 0x1006);
constexpr StoneLayer kPatches = Layer(3.0f, 0.6f, 0.3f, 1.4f, 0.22f, 0.62f, 0x1007, false);

/// `base` with the blobs of layer `s` drawn on it (faded to their mean when too small).
float Stones(const StoneLayer& s, std::uint32_t seed, float x, float y, float w, float base) {
  const float mean = Lerp(base, s.mean_albedo, s.coverage);
  const float contrast = Resolve(w, 2.0f * s.r_max);
  if (contrast <= 0.0f) return mean;
  const int i = FloorInt(x * s.inv_cell), j = FloorInt(y * s.inv_cell);
  const std::uint32_t h = CellHash(seed ^ s.salt, i, j);
  if (Unit(h) >= s.density) return Lerp(mean, base, contrast);
  const std::uint32_t g = Mix(h);  // four more uniform bytes for the blob's parameters
  const float r = Lerp(s.r_min, s.r_max, ByteUnit(g, 0));
  const float m = r * s.inv_cell;  // keeps the blob inside its cell
  const float du = x - (static_cast<float>(i) + m + (1.0f - 2.0f * m) * ByteUnit(g, 1)) * s.cell;
  const float dv = y - (static_cast<float>(j) + m + (1.0f - 2.0f * m) * ByteUnit(g, 2)) * s.cell;
  const float reach = (s.relief ? 1.5f : 1.0f) * r + w;
  if (std::abs(du) >= reach || std::abs(dv) >= reach) return Lerp(mean, base, contrast);
  const float aspect = 0.55f + 0.45f * ByteUnit(h, 0);
  const float inv_r = 1.0f / r, inv_b = inv_r / aspect, b = r * aspect;
  const float inv_w = 1.0f / (w + 1e-6f);
  const float c = 2.0f * ByteUnit(g, 3) - 1.0f;
  const float sn = (h & 256u ? 1.0f : -1.0f) * std::sqrt(1.0f - c * c);
  auto coverage_at = [&](float u, float v) {  // antialiased inside test of the ellipse
    const float a = (c * u + sn * v) * inv_r, e = (-sn * u + c * v) * inv_b;
    return Saturate(0.5f - (std::sqrt(a * a + e * e) - 1.0f) * b * inv_w);
  };
  float stone = Lerp(s.a_lo, s.a_hi, ByteUnit(h, 1));
  float detail = base;
  if (s.relief) {
    stone *= 1.0f + 0.35f * (0.6f * du + 0.8f * dv) * inv_r;
    detail = Lerp(base, 0.7f * base, coverage_at(du + 0.35f * r, dv + 0.45f * r));
  }
  return Lerp(mean, Lerp(detail, stone, coverage_at(du, dv)), contrast);
}

// Crop plants: a star-shaped blob per plant.
constexpr float kPlantR = 0.12f;   // largest plant radius, m
constexpr float kRowBand = 0.1f;   // half width of the band plants cover on average, m
constexpr float kRowCover = 0.5f;  // mean plant coverage inside that band
constexpr float kPlantMean = 0.47f;
constexpr float kRutWidth = 0.45f;

/// A star-shaped rosette (a crop plant or a weed) of radius r0 whose centre is (du, dv) away,
/// drawn over `under`; the hash h picks the leaf count and orientation.
float Rosette(std::uint32_t h, float du, float dv, float r0, float tone, float fw, float under) {
  const float d2 = du * du + dv * dv;
  if (d2 >= r0 * r0) return under;
  const float d = std::sqrt(d2) + 1e-6f;
  // cos(n theta + phi) and sin(...) from (du + i dv)^n, without trigonometry.
  const int leaves = 4 + static_cast<int>((h >> 24) % 3u);
  float pr = 1.0f, pi = 0.0f;
  const float zr = du / d, zi = dv / d;
  for (int i = 0; i < leaves; ++i) {
    const float t = pr * zr - pi * zi;
    pi = pr * zi + pi * zr;
    pr = t;
  }
  const float c = 2.0f * ByteUnit(h, 0) - 1.0f;
  const float s = (h & 256u ? 1.0f : -1.0f) * std::sqrt(1.0f - c * c);
  const float cos_n = pr * c - pi * s, sin_n = pr * s + pi * c;
  const float edge = r0 * (0.45f + 0.55f * std::sqrt(0.5f + 0.5f * cos_n));
  float leaf = tone * (0.8f + 0.3f * d / r0);
  if (cos_n > 0.3f) leaf *= 1.0f - 0.22f * Coverage(std::abs(sin_n) * d - 0.003f, fw);
  return Lerp(under, leaf, Coverage(d - edge, fw));
}

/// One crop plant of row k, slot j, drawn over `under`.
float DrawPlant(std::uint32_t seed, int k, int j, float xk, float x, float y, float fw,
                float spacing, float under) {
  const std::uint32_t h = CellHash(seed ^ 0x2001u, k, j);
  if (Unit(h) < 0.08f) return under;  // a gap in the row
  const std::uint32_t g = Mix(h);
  const float r0 = Lerp(0.07f, kPlantR, ByteUnit(g, 0));
  const float du = x - (xk + 0.05f * ByteUnit(g, 1) - 0.025f);
  const float dv = y - ((static_cast<float>(j) + 0.5f) * spacing + 0.1f * ByteUnit(g, 2) - 0.05f);
  return Rosette(h, du, dv, r0, Lerp(0.4f, 0.56f, ByteUnit(h, 1)), fw, under);
}

/// Weeds in grass: a rosette in some cells of a 0.3 m grid, darker or lighter than the grass.
float Weeds(std::uint32_t seed, float x, float y, float fw, float under) {
  constexpr float kCell = 0.3f, kMax = 0.09f;
  const float contrast = Resolve(fw, 2.0f * kMax);
  if (contrast <= 0.0f) return under;
  const int i = FloorInt(x * (1.0f / kCell)), j = FloorInt(y * (1.0f / kCell));
  const std::uint32_t h = CellHash(seed ^ 0x2002u, i, j);
  if (Unit(h) > 0.55f) return under;
  const std::uint32_t g = Mix(h);
  const float r0 = Lerp(0.03f, kMax, ByteUnit(g, 0));
  const float du = x - (static_cast<float>(i) + 0.3f + 0.4f * ByteUnit(g, 1)) * kCell;
  const float dv = y - (static_cast<float>(j) + 0.3f + 0.4f * ByteUnit(g, 2)) * kCell;
  const float tone =
      g & 0x80000000u ? Lerp(0.2f, 0.3f, ByteUnit(h, 1)) : Lerp(0.52f, 0.62f, ByteUnit(h, 1));
  return Lerp(under, Rosette(h, du, dv, r0, tone, fw, under), contrast);
}

/// Bright ({noise > hi}) and dark ({noise < lo}) patches of size `size` filtered
/// anisotropically: where the pixel's long side would fade them, up to `max_taps` along it,
/// each filtered by max(short side, long side / taps), as GPUs filter textures seen at grazing
/// angles.
void Patches(const NoiseTable& n, float x, float y, float size, float hi, float lo,
             const Footprint& f, int frame, int max_taps, float* bright, float* dark) {
  int taps = 1;
  float fw = f.w;
  if (f.w > 0.5f * size) {  // isotropic filtering would fade them
    taps = std::clamp(static_cast<int>(f.w / (1.5f * f.minor + 1e-6f)) + 1, 1, max_taps);
    fw = std::max(f.minor, f.w / static_cast<float>(taps));
    if (fw >= size) taps = 1;
  }
  *bright = *dark = 0.0f;
  for (int k = 0; k < taps; ++k) {
    const float s =
        taps == 1 ? 0.0f : (static_cast<float>(k) + 0.5f) / static_cast<float>(taps) - 0.5f;
    const NoiseTable::Patches p = n.Speckles(x + s * f.ax, y + s * f.ay, size, fw, frame);
    *bright += p.Above(hi), *dark += p.Below(lo);
  }
  *bright /= static_cast<float>(taps), *dark /= static_cast<float>(taps);
}

float SoilAlbedo(const World& w, float x, float y, const Footprint& f) {
  const NoiseTable& n = w.noise;
  const float fw = f.w;
  float a = 0.31f + 0.04f * n.Value(x * (1.0f / 23.0f), y * (1.0f / 23.0f)) +
            0.16f * n.Fbm(x + 71.3f, y - 12.9f, fw, 0.8f, 4, 0.72f);
  float crumbs, hollows, crust, unused;
  Patches(n, x, y, 0.045f, 0.35f, -0.3f, f, 1, 2, &crumbs, &hollows);
  a = Lerp(a, 0.48f, crumbs);  // dry crumbs
  a = Lerp(a, 0.2f, hollows);  // moist hollows
  Patches(n, x, y, 0.35f, 0.45f, -2.0f, f, 6, 3, &crust, &unused);
  a = Lerp(a, 0.42f, 0.6f * crust);  // drier crust
  a = Stones(kClods, w.seed, x, y, fw, a);
  a = Stones(kCoarseStones, w.seed, x, y, fw, a);
  return Stones(kFineStones, w.seed, x, y, fw, a);
}

float GrassAlbedo(const World& w, float x, float y, const Footprint& f, float base) {
  const NoiseTable& n = w.noise;
  const float fw = f.w;
  float a = base + 0.05f * n.Value((x - 40.0f) * (1.0f / 17.0f), (y + 9.0f) * (1.0f / 17.0f)) +
            0.2f * n.Fbm(x + 33.1f, y + 5.7f, fw, 1.5f, 4, 0.8f);
  float blades, gaps, dry, clumps, clover, unused;
  Patches(n, x, y, 0.035f, 0.3f, -2.0f, f, 3, 2, &blades, &unused);
  Patches(n, x, y, 0.06f, 0.35f, -2.0f, f, 4, 2, &gaps, &unused);
  a = Lerp(a, 0.62f, 0.8f * blades);  // sunlit blades
  a = Lerp(a, 0.2f, 0.85f * gaps);    // gaps between tufts
  Patches(n, x, y, 0.28f, 0.45f, -0.4f, f, 5, 3, &dry, &clumps);
  Patches(n, x, y, 0.9f, 0.45f, -2.0f, f, 6, 2, &clover, &unused);
  a = Lerp(a, 0.28f, 0.6f * clumps);  // darker clumps
  a = Lerp(a, 0.56f, 0.45f * dry);    // dry, uneven growth
  a = Lerp(a, 0.3f, 0.5f * clover);   // clover, weeds
  a = Stones(kGrassTufts, w.seed, x, y, fw, a);
  return Weeds(w.seed, x, y, fw, a);
}

float GravelAlbedo(const World& w, float x, float y, float fw) {
  const float a = 0.52f + 0.12f * w.noise.Fbm(x + 7.0f, y - 3.0f, fw, 0.8f, 6, 0.6f);
  return Stones(kPebbles, w.seed, x, y, fw, a);
}

float PlantsOver(const World& w, float x, float y, const Footprint& f, float soil) {
  const float period = w.layout.row_period_m, spacing = w.layout.plant_spacing_m;
  const float band = FilteredPulses(x + kRowBand - 0.5f * period, period, 2.0f * kRowBand, f.wx);
  const float mean = Lerp(soil, kPlantMean, kRowCover * band);
  const float contrast = Resolve(f.w, 2.0f * kPlantR);
  if (contrast <= 0.0f) return mean;
  const int k = FloorInt(x / period);
  const float xk = (static_cast<float>(k) + 0.5f) * period;
  float detail = soil;
  if (std::abs(x - xk) < kPlantR + 0.03f) {
    const int j = FloorInt(y / spacing);
    for (int dj = -1; dj <= 1; ++dj) {
      detail = DrawPlant(w.seed, k, j + dj, xk, x, y, f.w, spacing, detail);
    }
  }
  return Lerp(mean, detail, contrast);
}

/// Wheel tracks of every lane: compacted bare soil with tread marks, over `under`.
float Tramlines(const World& w, float x, float y, const Footprint& f, float under) {
  const Layout& L = w.layout;
  const float left = 0.5f * L.lane_width_m - 0.5f * L.tramline_gauge_m - 0.5f * kRutWidth;
  const float right = left + L.tramline_gauge_m;
  const float cover = FilteredPulses(x - left, L.lane_width_m, kRutWidth, f.wx) +
                      FilteredPulses(x - right, L.lane_width_m, kRutWidth, f.wx);
  if (cover <= 0.0f) return under;
  const float lane_x = L.lane_width_m * (static_cast<float>(FloorInt(x / L.lane_width_m)) + 0.5f);
  const float across = std::abs(std::abs(x - lane_x) - 0.5f * L.tramline_gauge_m);
  const float tread = FilteredPulses(y + 0.5f * across, 0.2f, 0.06f, f.wy);
  const float rut = 0.40f + 0.1f * w.noise.Fbm(x + 3.3f, y, f.w, 0.5f, 3, 0.65f) -
                    0.05f * tread * Resolve(f.wy, 0.12f);
  return Lerp(under, rut, Saturate(cover));
}

float CropArea(const World& w, float x, float y, const Footprint& f) {
  if (w.scenario == Scenario::kOrchard) {
    const float period = w.layout.row_period_m;
    const float strip = FilteredPulses(x + 0.7f - 0.5f * period, period, 1.4f, f.wx);
    float a = strip < 1.0f ? GrassAlbedo(w, x, y, f, 0.44f) : 0.0f;
    if (strip > 0.0f) {
      const float soil = Stones(kLitter, w.seed, x, y, f.w, SoilAlbedo(w, x, y, f));
      a = Lerp(a, soil, strip);
    }
    return a;
  }
  return Tramlines(w, x, y, f, PlantsOver(w, x, y, f, SoilAlbedo(w, x, y, f)));
}

/// The distinctive control: a non-repetitive patchwork of soil, grass and gravel with unique
/// large markings.
float Patchwork(const World& w, float x, float y, const Footprint& f) {
  const NoiseTable& n = w.noise;
  const float g = Saturate(0.5f + 6.0f * n.Fbm(x + 500.0f, y + 300.0f, f.w, 16.0f, 3, 0.5f));
  const float r = Saturate(-1.5f + 8.0f * n.Fbm(x - 200.0f, y + 900.0f, f.w, 11.0f, 3, 0.5f));
  float a = g < 1.0f ? SoilAlbedo(w, x, y, f) : 0.0f;
  if (g > 0.0f) a = Lerp(a, GrassAlbedo(w, x, y, f, 0.42f), g);
  if (r > 0.0f) a = Lerp(a, GravelAlbedo(w, x, y, f.w), r);
  a += 0.1f * n.Fbm(x - 77.0f, y + 41.0f, f.w, 7.0f, 3, 0.5f);
  return Stones(kPatches, w.seed, x, y, f.w, a);
}

float FarmTrack(const World& w, float x, float y, const Footprint& f) {
  const float dx = std::abs(x - w.layout.track_x_m);
  float a = GravelAlbedo(w, x, y, f.w);
  const float ruts = Coverage(std::abs(dx - 0.8f) - 0.25f, f.wx);
  a = Lerp(a, 0.8f * a, ruts);
  const float middle = Coverage(dx - 0.3f, f.wx);
  return middle > 0.0f ? Lerp(a, GrassAlbedo(w, x, y, f, 0.40f), middle) : a;
}

}  // namespace

float GroundAlbedo(const World& w, float x, float y, const Footprint& f) {
  const Layout& L = w.layout;
  // Signed distance to the crop area (negative inside), then to the headland's outer edge.
  const float sd = std::max(std::max(-x, x - L.width_m), std::max(-y, y - L.length_m));
  const float crop = Coverage(sd, f.w);
  const float meadow = Coverage(L.headland_m - sd, f.w);
  float a = 0.0f;
  if (crop > 0.0f) {
    a = w.scenario == Scenario::kDistinctive ? Patchwork(w, x, y, f) : CropArea(w, x, y, f);
  }
  if (crop < 1.0f) {
    const float grass = GrassAlbedo(w, x, y, f, Lerp(0.43f, 0.36f, meadow));
    a = Lerp(grass, a, crop);
  }
  const float track = Coverage(std::abs(x - L.track_x_m) - 0.5f * L.track_width_m, f.wx);
  if (track > 0.0f) a = Lerp(a, FarmTrack(w, x, y, f), track);
  return a;
}

}  // namespace furrow::sim

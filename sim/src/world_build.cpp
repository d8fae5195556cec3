// Scenario presets: the layout, lanes, sun and objects of the field, orchard and distinctive
// worlds. The surroundings and headland objects shared by all are in world_surroundings.cpp.
#include <algorithm>
#include <cmath>

#include "world.hpp"

namespace furrow::sim {
namespace {

/// Orchard: rows of small trees along y in the crop area; alleys between them are the lanes.
void AddOrchard(World* world) {
  const Layout& L = world->layout;
  LayoutRng rng(world->seed ^ 0x0c4a4dU);
  const int rows = static_cast<int>(L.width_m / L.row_period_m);
  for (int k = 0; k < rows; ++k) {
    const float x = (static_cast<float>(k) + 0.5f) * L.row_period_m;
    for (float y = 0.5f * L.tree_spacing_m; y < L.length_m; y += L.tree_spacing_m) {
      AddTree(world, &rng, x + rng.Uniform(-0.1f, 0.1f), y + rng.Uniform(-0.15f, 0.15f),
              rng.Uniform(3.3f, 4.0f));
    }
  }
}

/// Distinctive control: unique rocks, bushes, posts and crates between the lanes.
void AddScatter(World* world) {
  const Layout& L = world->layout;
  LayoutRng rng(world->seed ^ 0x5ca77eU);
  std::vector<Primitive>& o = world->objects;
  for (float x = L.lane_width_m; x < L.width_m - 1.0f; x += L.lane_width_m) {
    for (float y = rng.Uniform(2.0f, 6.0f); y < L.length_m - 2.0f; y += rng.Uniform(4.0f, 8.0f)) {
      const Vec3 c{x + rng.Uniform(-0.5f, 0.5f), y, 0.0f};
      const float yaw = rng.Uniform(0.0f, kPiF);
      const std::uint32_t seed = rng.Next();
      switch (seed % 5u) {
        case 0: {
          const Vec3 r{rng.Uniform(0.3f, 0.8f), rng.Uniform(0.3f, 0.7f), rng.Uniform(0.2f, 0.5f)};
          o.push_back(MakeEllipsoid({c.x, c.y, 0.6f * r.z}, r, yaw, Material::kStone, seed));
          break;
        }
        case 1:
          for (int i = 0; i < 2; ++i) {
            const float r = rng.Uniform(0.45f, 0.9f);
            o.push_back(
                MakeEllipsoid({c.x + rng.Uniform(-0.3f, 0.3f), c.y + rng.Uniform(-0.4f, 0.4f), r},
                              {r, r, r * 0.9f}, yaw, Material::kFoliage, seed + i));
          }
          break;
        case 2: {
          const float h = rng.Uniform(0.6f, 1.1f);
          o.push_back(MakeBox({c.x, c.y, h}, {0.08f, 0.08f, h}, yaw, Material::kWood, seed));
          break;
        }
        case 3: {
          const Vec3 h{rng.Uniform(0.3f, 0.6f), rng.Uniform(0.3f, 0.6f), rng.Uniform(0.25f, 0.5f)};
          const Material m = seed & 8u ? Material::kWood : Material::kMetal;
          o.push_back(MakeBox({c.x, c.y, h.z}, h, yaw, m, seed));
          break;
        }
        default:
          o.push_back(
              MakeBox({c.x, c.y, 0.2f}, {0.4f, 0.2f, 0.2f}, yaw, Material::kConcrete, seed));
      }
    }
  }
}

/// Groups of consecutive objects with one non-zero tag, with their bounding volumes.
void FormGroups(World* world) {
  const std::vector<Primitive>& o = world->objects;
  for (std::uint32_t i = 0; i < o.size();) {
    Group g;
    g.begin = i;
    g.lo = o[i].lo, g.hi = o[i].hi;
    for (++i; i < o.size() && o[i].group != 0 && o[i].group == o[g.begin].group; ++i) {
      g.lo = {std::min(g.lo.x, o[i].lo.x), std::min(g.lo.y, o[i].lo.y),
              std::min(g.lo.z, o[i].lo.z)};
      g.hi = {std::max(g.hi.x, o[i].hi.x), std::max(g.hi.y, o[i].hi.y),
              std::max(g.hi.z, o[i].hi.z)};
    }
    g.end = i;
    g.sphere_c = 0.5f * (g.lo + g.hi);
    const Vec3 half = 0.5f * (g.hi - g.lo);
    float r = 0.0f;  // the members' spheres about the same centre, when that is tighter
    for (std::uint32_t k = g.begin; k < g.end; ++k)
      r = std::max(r, Norm(o[k].sphere_c - g.sphere_c) + std::sqrt(o[k].sphere_r2));
    g.sphere_r2 = std::min(Dot(half, half), 1.002f * r * r);
    world->groups.push_back(g);
  }
}

Primitive Make(Shape shape, Vec3 c, Vec3 half, Mat3 M, Material m, std::uint32_t seed) {
  Primitive p;
  p.shape = shape, p.c = c, p.half = half, p.M = M, p.material = m, p.seed = seed;
  return p;
}

}  // namespace

Primitive MakeBox(Vec3 c, Vec3 half, float yaw, Material m, std::uint32_t seed) {
  return Make(Shape::kBox, c, half, YawFrame(yaw), m, seed);
}

Primitive MakeGable(Vec3 c, Vec3 half, float yaw, Material m, std::uint32_t seed) {
  return Make(Shape::kGable, c, half, YawFrame(yaw), m, seed);
}

Primitive MakeCylinder(Vec3 c, float radius, float half_length, bool vertical, float yaw,
                       Material m, std::uint32_t seed) {
  Mat3 M = YawFrame(yaw);
  if (!vertical) {  // local z along the horizontal axis, local x up
    const float cy = std::cos(yaw), sy = std::sin(yaw);
    M = Mat3{{0, 0, 1}, {sy, -cy, 0}, {cy, sy, 0}};
  }
  return Make(Shape::kCylinder, c, {radius, radius, half_length}, M, m, seed);
}

Primitive MakeEllipsoid(Vec3 c, Vec3 radii, float yaw, Material m, std::uint32_t seed) {
  return Make(Shape::kEllipsoid, c, radii, YawFrame(yaw), m, seed);
}

void AddBillboard(World* world, Vec3 a, Vec3 b, float height, float top_amp, Material m,
                  std::uint32_t seed) {
  constexpr float kSegment = 20.0f;
  const Vec3 d = b - a;
  const float length = std::sqrt(d.x * d.x + d.y * d.y);
  const Vec3 x{d.x / length, d.y / length, 0.0f};
  const int n = static_cast<int>(std::ceil(length / kSegment));
  for (int i = 0; i < n; ++i) {
    const float s0 = length * static_cast<float>(i) / static_cast<float>(n);
    const Vec3 start = a + s0 * x;
    Primitive p = Make(Shape::kBillboard, {start.x, start.y, 0.0f},
                       {length / static_cast<float>(n), 0.0f, height},
                       Mat3{x, {-x.y, x.x, 0.0f}, {0, 0, 1}}, m, seed);
    p.top_amp = top_amp;
    p.along0 = s0;
    world->objects.push_back(p);
  }
}

void AddTree(World* world, LayoutRng* rng, float x, float y, float height) {
  const std::uint32_t seed = rng->Next();
  const auto tag = static_cast<std::uint32_t>(world->objects.size()) + 1u;
  world->objects.push_back(MakeCylinder({x, y, 0.25f * height}, 0.08f + 0.012f * height,
                                        0.25f * height, true, 0.0f, Material::kBark, seed));
  world->objects.back().group = tag;
  const float r = 0.3f * height;
  const int blobs = 5 + static_cast<int>(seed % 2u);
  for (int i = 0; i < blobs; ++i) {
    const float s = rng->Uniform(0.42f, 0.62f);
    const Vec3 c{x + rng->Uniform(-0.55f, 0.55f) * r, y + rng->Uniform(-0.55f, 0.55f) * r,
                 height * (1.0f - 0.45f * s) + rng->Uniform(-0.2f, 0.05f) * height};
    const Vec3 radii{r * s, r * s * rng->Uniform(0.8f, 1.1f), 0.45f * height * s};
    world->objects.push_back(
        MakeEllipsoid(c, radii, rng->Uniform(0.0f, kPiF), Material::kFoliage, seed + 1 + i));
    world->objects.back().group = tag;
  }
}

World BuildWorld(const SimConfig& config) {
  World world(config.seed);
  world.scenario = config.scenario;
  world.seed = Mix(static_cast<std::uint32_t>(config.seed) ^
                   Mix(static_cast<std::uint32_t>(config.seed >> 32) + 0x5eedU));
  Layout& L = world.layout;
  if (config.scenario == Scenario::kOrchard) {
    L.row_period_m = 4.5f;
    for (float x = L.row_period_m; x < L.width_m - 1.0f; x += L.row_period_m) {
      world.lane_x.push_back(x);
    }
  } else {
    for (float x = 0.5f * L.lane_width_m; x < L.width_m; x += L.lane_width_m) {
      world.lane_x.push_back(x);
    }
  }
  LayoutRng rng(world.seed ^ 0x50aU);
  const float azimuth = rng.Uniform(110.0f, 250.0f) * kPiF / 180.0f;  // from north, clockwise
  const float elevation = 38.0f * kPiF / 180.0f;
  world.sun = {std::sin(azimuth) * std::cos(elevation), std::cos(azimuth) * std::cos(elevation),
               std::sin(elevation)};
  AddSurroundings(&world);
  AddHeadlandObjects(&world);
  if (config.scenario == Scenario::kOrchard) AddOrchard(&world);
  if (config.scenario == Scenario::kDistinctive) AddScatter(&world);
  for (Primitive& p : world.objects)
    FinishPrimitive(&p);
  FormGroups(&world);
  BuildShadowMap(&world);
  return world;
}

}  // namespace furrow::sim

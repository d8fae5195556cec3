// What surrounds the field in every scenario. Far (30-150 m): tree lines, woods, a hedge, a farm
// with a barn, a house and silos, a power line along the farm track. Near, in the headlands (so
// that loops are possible mostly at the field edges): bales, a trough, a fence, a trailer, a
// stack of square bales and a lone tree. Positions are fixed per scenario, jittered by the seed.
#include <cmath>

#include "world.hpp"

namespace furrow::sim {
namespace {

/// Trees along a line from (x0, y0) to (x1, y1), one every `spacing` (jittered), some missing.
void TreeLine(World* world, LayoutRng* rng, Vec3 a, Vec3 b, float spacing, float h_lo, float h_hi) {
  const Vec3 d = b - a;
  const float length = std::sqrt(d.x * d.x + d.y * d.y);
  for (float s = rng->Uniform(0.0f, spacing); s < length; s += spacing * rng->Uniform(0.7f, 1.3f)) {
    if (rng->Uniform(0.0f, 1.0f) < 0.15f) continue;
    const float f = s / length;
    AddTree(world, rng, a.x + f * d.x + rng->Uniform(-2.0f, 2.0f),
            a.y + f * d.y + rng->Uniform(-2.0f, 2.0f), rng->Uniform(h_lo, h_hi));
  }
}

void Farm(World* world, LayoutRng* rng, float x, float y) {
  std::vector<Primitive>& o = world->objects;
  const float yaw = rng->Uniform(-0.15f, 0.15f);
  o.push_back(
      MakeBox({x, y, 3.5f}, {16.0f, 8.0f, 3.5f}, kPiF / 2 + yaw, Material::kMetal, rng->Next()));
  o.push_back(
      MakeGable({x, y, 8.5f}, {16.5f, 8.6f, 1.5f}, kPiF / 2 + yaw, Material::kRoof, rng->Next()));
  const float hx = x + 6.0f, hy = y - 28.0f;
  o.push_back(MakeBox({hx, hy, 2.7f}, {6.0f, 4.5f, 2.7f}, yaw, Material::kBrick, rng->Next()));
  o.push_back(MakeGable({hx, hy, 7.0f}, {6.4f, 4.9f, 1.6f}, yaw, Material::kRoof, rng->Next()));
  for (int i = 0; i < 2; ++i) {
    const float sx = x - 14.0f, sy = y + 14.0f + 8.0f * static_cast<float>(i);
    o.push_back(
        MakeCylinder({sx, sy, 8.0f}, 3.2f, 8.0f, true, 0.0f, Material::kMetal, rng->Next()));
    o.push_back(
        MakeEllipsoid({sx, sy, 16.0f}, {3.2f, 3.2f, 1.4f}, 0.0f, Material::kMetal, rng->Next()));
  }
  o.push_back(MakeBox({x + 22.0f, y + 4.0f, 1.2f}, {4.0f, 6.0f, 1.2f}, yaw, Material::kConcrete,
                      rng->Next()));
}

void PowerLine(World* world, LayoutRng* rng, float x, float y0, float y1) {
  for (float y = y0 + rng->Uniform(0.0f, 10.0f); y < y1; y += 40.0f) {
    world->objects.push_back(
        MakeCylinder({x, y, 4.5f}, 0.13f, 4.5f, true, 0.0f, Material::kWood, rng->Next()));
    world->objects.push_back(
        MakeBox({x, y, 8.6f}, {0.9f, 0.06f, 0.06f}, 0.0f, Material::kWood, rng->Next()));
  }
}

void RoundBale(World* world, LayoutRng* rng, float x, float y, Material m) {
  world->objects.push_back(
      MakeCylinder({x, y, 0.75f}, 0.75f, 0.6f, false, rng->Uniform(0.0f, kPiF), m, rng->Next()));
}

void Fence(World* world, LayoutRng* rng, float x, float y0, float y1) {
  for (float y = y0; y <= y1 + 1e-3f; y += 2.5f) {
    const float h = rng->Uniform(0.6f, 0.68f);
    world->objects.push_back(MakeBox({x, y, h}, {0.06f, 0.06f, h}, rng->Uniform(-0.1f, 0.1f),
                                     Material::kWood, rng->Next()));
  }
  const float mid = 0.5f * (y0 + y1), half = 0.5f * (y1 - y0);
  for (float z : {0.45f, 0.95f}) {
    world->objects.push_back(
        MakeBox({x + 0.08f, mid, z}, {0.025f, half, 0.05f}, 0.0f, Material::kWood, rng->Next()));
  }
}

void Trailer(World* world, LayoutRng* rng, float x, float y) {
  std::vector<Primitive>& o = world->objects;
  const float yaw = rng->Uniform(0.0f, kPiF);
  const float c = std::cos(yaw), s = std::sin(yaw);
  o.push_back(MakeBox({x, y, 0.95f}, {2.2f, 1.0f, 0.12f}, yaw, Material::kWood, rng->Next()));
  o.push_back(MakeBox({x - 1.0f * s, y + 1.0f * c, 1.3f}, {2.2f, 0.03f, 0.3f}, yaw,
                      Material::kMetal, rng->Next()));
  o.push_back(MakeBox({x + 1.0f * s, y - 1.0f * c, 1.3f}, {2.2f, 0.03f, 0.3f}, yaw,
                      Material::kMetal, rng->Next()));
  for (float side : {-1.0f, 1.0f}) {
    o.push_back(MakeCylinder({x - side * 1.1f * s, y + side * 1.1f * c, 0.42f}, 0.42f, 0.12f, false,
                             yaw + kPiF / 2, Material::kStone, rng->Next()));
  }
  o.push_back(MakeBox({x + 2.9f * c, y + 2.9f * s, 0.7f}, {0.8f, 0.05f, 0.05f}, yaw,
                      Material::kMetal, rng->Next()));
}

}  // namespace

void AddSurroundings(World* world) {
  const float W = world->layout.width_m, L = world->layout.length_m;
  LayoutRng rng(world->seed ^ 0x5a77U);
  // North: a tree line at ~45 m, woods at ~135 m.
  TreeLine(world, &rng, {-70.0f, L + 45.0f, 0}, {W + 70.0f, L + 45.0f, 0}, 8.0f, 9.0f, 16.0f);
  AddBillboard(world, {-260.0f, L + 135.0f, 0}, {W + 260.0f, L + 135.0f, 0}, 17.0f, 5.0f,
               Material::kFoliage, rng.Next());
  // East: a hedge with a few trees at ~32 m, the farm at ~90 m.
  AddBillboard(world, {W + 32.0f, -70.0f, 0}, {W + 32.0f, L + 70.0f, 0}, 2.8f, 0.8f,
               Material::kHedge, rng.Next());
  TreeLine(world, &rng, {W + 33.0f, -60.0f, 0}, {W + 33.0f, L + 60.0f, 0}, 26.0f, 8.0f, 12.0f);
  Farm(world, &rng, W + 95.0f, 0.6f * L);
  // South: a sparse tree line at ~55 m, woods at ~150 m.
  TreeLine(world, &rng, {-60.0f, -55.0f, 0}, {W + 60.0f, -55.0f, 0}, 15.0f, 7.0f, 14.0f);
  AddBillboard(world, {-260.0f, -150.0f, 0}, {W + 260.0f, -150.0f, 0}, 15.0f, 5.0f,
               Material::kFoliage, rng.Next());
  // West: the power line along the farm track, woods at ~110 m.
  PowerLine(world, &rng, world->layout.track_x_m - 3.5f, -160.0f, L + 160.0f);
  AddBillboard(world, {-110.0f, -220.0f, 0}, {-110.0f, L + 220.0f, 0}, 15.0f, 6.0f,
               Material::kFoliage, rng.Next());
}

void AddHeadlandObjects(World* world) {
  // The path uses the western lanes (x < 25 m); turns reach at most 6.5 m into the headlands.
  const float L = world->layout.length_m;
  LayoutRng rng(world->seed ^ 0x4eadU);
  std::vector<Primitive>& o = world->objects;
  RoundBale(world, &rng, -4.0f, L + 6.5f, Material::kHay);
  RoundBale(world, &rng, -2.0f, L + 7.6f, Material::kHay);
  RoundBale(world, &rng, -5.6f, L + 8.2f, Material::kHay);
  RoundBale(world, &rng, 19.0f, L + 8.4f, Material::kWrap);
  RoundBale(world, &rng, 20.7f, L + 8.6f, Material::kWrap);
  AddTree(world, &rng, 30.0f, L + 8.0f, 11.0f);
  o.push_back(MakeBox({11.0f, -8.6f, 0.35f}, {1.5f, 0.4f, 0.35f}, rng.Uniform(-0.2f, 0.2f),
                      Material::kMetal, rng.Next()));
  Trailer(world, &rng, -5.0f, -6.0f);
  for (int i = 0; i < 3; ++i) {
    o.push_back(MakeBox({24.0f + 1.25f * static_cast<float>(i), -8.0f, 0.45f}, {0.6f, 1.2f, 0.45f},
                        0.05f * static_cast<float>(i), Material::kHay, rng.Next()));
  }
  o.push_back(
      MakeBox({24.6f, -8.0f, 1.35f}, {0.6f, 1.2f, 0.45f}, 0.1f, Material::kHay, rng.Next()));
  Fence(world, &rng, -8.5f, 4.0f, 34.0f);
  for (int i = 0; i < 5; ++i) {
    const Vec3 r{rng.Uniform(0.3f, 0.6f), rng.Uniform(0.3f, 0.5f), rng.Uniform(0.2f, 0.4f)};
    o.push_back(MakeEllipsoid(
        {-5.0f + rng.Uniform(-1.0f, 1.0f), 0.45f * L + rng.Uniform(-1.0f, 1.0f), 0.5f * r.z}, r,
        rng.Uniform(0.0f, kPiF), Material::kStone, rng.Next()));
  }
}

}  // namespace furrow::sim

#include "view.hpp"

#include <algorithm>
#include <cmath>

namespace furrow::sim {
namespace {

constexpr float kNear = 0.05f;  // metres; boxes are clipped to z >= kNear before projection

struct ScreenBox {
  int x0, y0, x1, y1;  // tile range, inclusive
  BinEntry entry;
};

/// Tile range covered by the projection of a group's bounding box clipped to z >= kNear.
template <class Box>
bool ProjectBox(const View& v, const Box& p, std::uint32_t id, ScreenBox* out) {
  Vec3 c[8];
  for (int i = 0; i < 8; ++i) {
    const Vec3 w{i & 1 ? p.hi.x : p.lo.x, i & 2 ? p.hi.y : p.lo.y, i & 4 ? p.hi.z : p.lo.z};
    const Vec3 d = w - v.o;
    c[i] = {Dot(v.rx, d), Dot(v.ry, d), Dot(v.rz, d)};
  }
  float u0 = 1e30f, v0 = 1e30f, u1 = -1e30f, v1 = -1e30f, z_min = 1e30f;
  auto add = [&](Vec3 q) {
    const float u = v.cx + v.fx * q.x / q.z, w = v.cy + v.fy * q.y / q.z;
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, w), v1 = std::max(v1, w);
    z_min = std::min(z_min, q.z);
  };
  for (int i = 0; i < 8; ++i) {
    if (c[i].z >= kNear) add(c[i]);
    for (int bit = 1; bit < 8; bit <<= 1) {  // the 12 edges, each once
      const int j = i | bit;
      if (j == i || (c[i].z >= kNear) == (c[j].z >= kNear)) continue;
      const float s = (kNear - c[i].z) / (c[j].z - c[i].z);
      add(c[i] + s * (c[j] - c[i]));
    }
  }
  if (z_min > 1e29f) return false;
  const float pad = 2.0f;
  if (u1 < -pad || v1 < -pad || u0 > static_cast<float>(v.width) + pad ||
      v0 > static_cast<float>(v.height) + pad) {
    return false;
  }
  auto tile = [](float x, int n) {
    return std::clamp(static_cast<int>(std::floor(x / kTile)), 0, n - 1);
  };
  const Vec3 to_sphere = p.sphere_c - v.o;
  *out = {
      tile(u0 - pad, v.tiles_x),
      tile(v0 - pad, v.tiles_y),
      tile(u1 + pad, v.tiles_x),
      tile(v1 + pad, v.tiles_y),
      {id, z_min, u0 - pad, v0 - pad, u1 + pad, v1 + pad, to_sphere, Dot(to_sphere, to_sphere)}};
  return true;
}

/// Per object: camera centre in its frame, vector to its bounding sphere, screen rectangle.
void CacheObjects(const World& world, View* v) {
  v->objects.resize(world.objects.size());
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const Primitive& p = world.objects[i];
    ObjectInView& ov = v->objects[i];
    ov.o_l = p.M * (v->o - p.c);
    ov.to_sphere = p.sphere_c - v->o;
    ov.to_sphere2 = Dot(ov.to_sphere, ov.to_sphere);
    ov.sphere_r2 = p.sphere_r2;
    ScreenBox b;
    if (ProjectBox(*v, p, 0, &b)) {
      ov.u0 = b.entry.u0, ov.v0 = b.entry.v0, ov.u1 = b.entry.u1, ov.v1 = b.entry.v1;
      ov.z_min = b.entry.z_min;
    }
  }
}

/// Tile lists (CSR) of the groups in view, each list nearest first.
void BinGroups(const World& world, View* v) {
  std::vector<ScreenBox> boxes;
  for (std::size_t i = 0; i < world.groups.size(); ++i) {
    ScreenBox b;
    if (ProjectBox(*v, world.groups[i], static_cast<std::uint32_t>(i), &b)) boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(), [](const ScreenBox& a, const ScreenBox& b) {
    return a.entry.z_min < b.entry.z_min ||
           (a.entry.z_min == b.entry.z_min && a.entry.group < b.entry.group);
  });
  const auto tiles = static_cast<std::size_t>(v->tiles_x * v->tiles_y);
  std::vector<std::uint32_t> count(tiles + 1, 0);
  const auto each_tile = [&](const ScreenBox& b, auto&& fn) {
    for (int ty = b.y0; ty <= b.y1; ++ty) {
      for (int tx = b.x0; tx <= b.x1; ++tx)
        fn(static_cast<std::size_t>(ty * v->tiles_x + tx));
    }
  };
  for (const ScreenBox& b : boxes)
    each_tile(b, [&](std::size_t t) { ++count[t + 1]; });
  for (std::size_t i = 0; i < tiles; ++i)
    count[i + 1] += count[i];
  v->tile_begin = count;
  v->entries.resize(count[tiles]);
  for (const ScreenBox& b : boxes) {
    each_tile(b, [&](std::size_t t) { v->entries[count[t]++] = b.entry; });
  }
}

}  // namespace

View MakeView(const World& world, const StereoCamera& camera, const Pose& T_w_c) {
  View v;
  const Eigen::Matrix3d R = T_w_c.rotation();
  auto vec = [](const Eigen::Vector3d& a) {
    return Vec3{static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z())};
  };
  v.o = vec(T_w_c.translation()), v.rx = vec(R.col(0)), v.ry = vec(R.col(1)), v.rz = vec(R.col(2));
  v.fx = static_cast<float>(camera.fx), v.fy = static_cast<float>(camera.fy);
  v.cx = static_cast<float>(camera.cx), v.cy = static_cast<float>(camera.cy);
  v.inv_fx = 1.0f / v.fx;
  v.du = v.inv_fx * v.rx, v.dv = (1.0f / v.fy) * v.ry;
  v.width = camera.width, v.height = camera.height;
  v.tiles_x = (v.width + kTile - 1) / kTile, v.tiles_y = (v.height + kTile - 1) / kTile;
  CacheObjects(world, &v);
  BinGroups(world, &v);
  return v;
}

}  // namespace furrow::sim

// One camera view of the world: the ray of every pixel and, per 8x8-pixel tile, the object
// groups whose bounding box projects into the tile (nearest first), so a pixel tests only a few.
#pragma once

#include <cstdint>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "world.hpp"

namespace furrow::sim {

constexpr int kTile = 8;

struct BinEntry {
  std::uint32_t group;   ///< index into World::groups
  float z_min;           ///< nearest depth of the group's bounding box in this camera
  float u0, v0, u1, v1;  ///< pixel rectangle of that box's projection (padded)
  Vec3 to_sphere;        ///< bounding sphere centre minus camera centre, world
  float to_sphere2;      ///< |to_sphere|^2

  bool Covers(float u, float v) const { return u >= u0 && u <= u1 && v >= v0 && v <= v1; }
};

/// Per object, what every ray of a view shares: the camera centre in the object's frame and
/// the vector to its bounding sphere.
struct ObjectInView {
  Vec3 o_l, to_sphere;
  float to_sphere2, sphere_r2;           ///< |to_sphere|^2 and the squared sphere radius
  float z_min = 0;                       ///< nearest depth of the bounding box in this camera
  float u0 = 1, v0 = 1, u1 = 0, v1 = 0;  ///< padded pixel rectangle (empty when not in view)

  bool Covers(float u, float v) const { return u >= u0 && u <= u1 && v >= v0 && v <= v1; }
};

struct View {
  Vec3 o;           ///< camera centre, world
  Vec3 rx, ry, rz;  ///< camera axes in the world (columns of R_w_c)
  float fx = 0, fy = 0, cx = 0, cy = 0;
  float inv_fx = 0;  ///< radians per pixel at the image centre
  Vec3 du, dv;       ///< change of a ray direction per pixel along u and v: rx / fx, ry / fy
  int width = 0, height = 0, tiles_x = 0, tiles_y = 0;
  std::vector<std::uint32_t> tile_begin;  ///< tile t owns entries [tile_begin[t], tile_begin[t+1])
  std::vector<BinEntry> entries;
  std::vector<ObjectInView> objects;  ///< indexed like World::objects

  /// World direction of the ray through pixel (u, v) (pixel centres at integers), with unit
  /// camera-z component: a hit at parameter t has depth Z = t.
  Vec3 Ray(float u, float v) const { return ((u - cx) / fx) * rx + ((v - cy) / fy) * ry + rz; }
  const BinEntry* TileBegin(int tx, int ty) const {
    return entries.data() + tile_begin[static_cast<std::size_t>(ty * tiles_x + tx)];
  }
  const BinEntry* TileEnd(int tx, int ty) const {
    return entries.data() + tile_begin[static_cast<std::size_t>(ty * tiles_x + tx) + 1];
  }
};

View MakeView(const World& world, const StereoCamera& camera, const Pose& T_w_c);

}  // namespace furrow::sim

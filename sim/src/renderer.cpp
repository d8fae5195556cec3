#include "renderer.hpp"

#include <algorithm>

#include "ground.hpp"
#include "primitives.hpp"
#include "rows.hpp"
#include "shading.hpp"
#include "view.hpp"

namespace furrow::sim {
namespace {

constexpr std::uint32_t kSky = 0xffffffffU;
constexpr std::uint32_t kGround = 0xfffffffeU;
constexpr float kGroundFar = 6000.0f;  // metres; beyond, the ground is haze
constexpr float kAmbient = 0.5f, kSunLight = 0.7f;
constexpr float kEdgeStep = 0.04f;  // radiance step (about 10 gray levels) worth antialiasing

struct Sample {
  float radiance, depth;
  std::uint32_t id;
};

float ShadeGround(const World& w, const View& v, Vec3 d, float t) {
  const float dist = t * Norm(d);
  if (dist > kGroundFar) return Haze(0.4f, dist);
  const Vec3 p = v.o + t * d;
  // Pixel footprint on the ground: the derivatives of the hit point along u and v.
  const float inv_dz = 1.0f / d.z;
  const Vec3 pu = t * (v.du - (v.du.z * inv_dz) * d), pv = t * (v.dv - (v.dv.z * inv_dz) * d);
  const float lu = Norm(pu), lv = Norm(pv);
  const Vec3 major = lv > lu ? pv : pu;
  const Footprint f{std::abs(pu.x) + std::abs(pv.x),
                    std::abs(pu.y) + std::abs(pv.y),
                    std::max(lu, lv),
                    std::min(lu, lv),
                    major.x,
                    major.y};
  const float albedo = GroundAlbedo(w, p.x, p.y, f);
  const float light = kAmbient + kSunLight * w.sun.z * w.shadow.Lit(p.x, p.y, f.w);
  return Haze(albedo * light, dist);
}

float ShadeObject(const World& w, const View& v, const Primitive& p, Vec3 d, const Hit& hit) {
  const float length = Norm(d), dist = hit.t * length;
  const float facing = std::abs(Dot(hit.n, d)) / length;
  const float footprint = dist / v.fx / std::max(facing, 0.2f);
  const float albedo = ObjectAlbedo(p, w.noise, hit, footprint);
  const float light = kAmbient + kSunLight * std::max(0.0f, Dot(hit.n, w.sun));
  return Haze(albedo * light, dist);
}

Sample Trace(const World& w, const View& v, float u, float y) {
  const Vec3 d = v.Ray(u, y);
  float t_best = 1e30f;
  std::uint32_t id = kSky;
  if (d.z < 0.0f) t_best = -v.o.z / d.z, id = kGround;
  const int tx = std::clamp(FloorInt(u) / kTile, 0, v.tiles_x - 1);
  const int ty = std::clamp(FloorInt(y) / kTile, 0, v.tiles_y - 1);
  Hit hit, h;
  const float inv_dd = 1.0f / Dot(d, d);
  for (const BinEntry* e = v.TileBegin(tx, ty); e != v.TileEnd(tx, ty); ++e) {
    if (e->z_min >= t_best) break;
    const Group& g = w.groups[e->group];
    if (!e->Covers(u, y) || !MayHit(e->to_sphere, e->to_sphere2, g.sphere_r2, d, inv_dd)) continue;
    for (std::uint32_t i = g.begin; i < g.end; ++i) {
      const ObjectInView& ov = v.objects[i];
      if (ov.z_min < t_best && ov.Covers(u, y) &&
          MayHit(ov.to_sphere, ov.to_sphere2, ov.sphere_r2, d, inv_dd) &&
          IntersectLocal(w.objects[i], w.noise, ov.o_l, d, 1e-3f, t_best, v.inv_fx, &h)) {
        t_best = h.t, id = i, hit = h;
      }
    }
  }
  if (id == kSky) return {SkyRadiance(w, Normalized(d), v.inv_fx), 0.0f, id};
  if (id == kGround) return {ShadeGround(w, v, d, t_best), t_best, id};
  return {ShadeObject(w, v, w.objects[id], d, hit), t_best, id};
}

/// Pass one: one ray through every pixel centre.
void TraceAll(const World& world, const View& view, int threads, cv::Mat* depth,
              RenderBuffers* out) {
  const int W = view.width, H = view.height;
  out->radiance.create(H, W, CV_32FC1);
  out->ids.create(H, W, CV_32SC1);
  if (depth) depth->create(H, W, CV_32FC1);
  ForRows(H, threads, [&](int y) {
    float* rad = out->radiance.ptr<float>(y);
    float* z = depth ? depth->ptr<float>(y) : nullptr;
    auto* id = out->ids.ptr<std::uint32_t>(y);
    for (int x = 0; x < W; ++x) {
      const Sample s = Trace(world, view, static_cast<float>(x), static_cast<float>(y));
      rad[x] = s.radiance, id[x] = s.id;
      if (z) z[x] = s.depth;
    }
  });
}

/// Pixels on visible silhouettes: a neighbour sees another surface at least kEdgeStep brighter
/// or darker. Reads pass one only; 1 = edge.
void Silhouettes(int threads, RenderBuffers* b) {
  const cv::Mat &first_ids = b->ids, &first_radiance = b->radiance;
  const int W = first_radiance.cols, H = first_radiance.rows;
  cv::Mat& edges = b->edges;
  edges.create(H, W, CV_8UC1);
  ForRows(H, threads, [&](int y) {
    const auto* id = first_ids.ptr<std::uint32_t>(y);
    const float* r = first_radiance.ptr<float>(y);
    std::uint8_t* e = edges.ptr<std::uint8_t>(y);
    auto differs = [&](int x, std::ptrdiff_t dx) {
      return id[x + dx] != id[x] && std::abs(r[x + dx] - r[x]) > kEdgeStep;
    };
    for (int x = 0; x < W; ++x) {
      const bool edge = (x > 0 && differs(x, -1)) || (x + 1 < W && differs(x, 1)) ||
                        (y > 0 && differs(x, -W)) || (y + 1 < H && differs(x, W));
      e[x] = edge ? 1 : 0;
    }
  });
}

/// Pass two, on the silhouette pixels: the average of four rotated-grid sub-samples, written
/// over pass one's radiance (the silhouettes were found before any pixel changed).
void Antialias(const World& world, const View& view, int threads, const cv::Mat& edges,
               cv::Mat* radiance) {
  static constexpr float kSub[4][2] = {
      {-0.125f, -0.375f}, {0.375f, -0.125f}, {0.125f, 0.375f}, {-0.375f, 0.125f}};
  ForRows(view.height, threads, [&](int y) {
    const std::uint8_t* e = edges.ptr<std::uint8_t>(y);
    float* rad = radiance->ptr<float>(y);
    for (int x = 0; x < view.width; ++x) {
      if (!e[x]) continue;
      float sum = 0.0f;
      for (const auto& s : kSub) {
        sum +=
            Trace(world, view, static_cast<float>(x) + s[0], static_cast<float>(y) + s[1]).radiance;
      }
      rad[x] = 0.25f * sum;
    }
  });
}

/// 0 sky, 1 ground, 2 object.
cv::Mat SurfaceClasses(const cv::Mat& ids) {
  cv::Mat out(ids.size(), CV_8UC1);
  for (int y = 0; y < ids.rows; ++y) {
    const auto* id = ids.ptr<std::uint32_t>(y);
    std::uint8_t* row = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < ids.cols; ++x)
      row[x] = id[x] == kSky ? 0 : (id[x] == kGround ? 1 : 2);
  }
  return out;
}

}  // namespace

Renderer::Renderer(const World& world, const StereoCamera& camera, int threads)
    : world_(world), camera_(camera), threads_(std::max(1, threads)) {}

void Renderer::Render(const Pose& T_w_c, RenderBuffers* buffers, cv::Mat* depth,
                      cv::Mat* surface) const {
  const View view = MakeView(world_, camera_, T_w_c);
  TraceAll(world_, view, threads_, depth, buffers);
  Silhouettes(threads_, buffers);
  Antialias(world_, view, threads_, buffers->edges, &buffers->radiance);
  if (surface) *surface = SurfaceClasses(buffers->ids);
}

}  // namespace furrow::sim

#include "primitives.hpp"

#include <algorithm>
#include <limits>

namespace furrow::sim {
namespace {

constexpr float kTiny = 1e-12f;

/// A half-space n . p <= k in the primitive's local frame.
struct Plane {
  Vec3 n;
  float k;
};

/// Entering hit of a ray with a convex polytope (intersection of half-spaces).
bool ClipConvex(const Plane* planes, int count, Vec3 p, Vec3 d, float t_min, float t_max,
                Hit* hit) {
  float t_in = -std::numeric_limits<float>::max(), t_out = std::numeric_limits<float>::max();
  int face = -1;
  for (int i = 0; i < count; ++i) {
    const float denom = Dot(planes[i].n, d);
    const float dist = planes[i].k - Dot(planes[i].n, p);
    if (std::abs(denom) < kTiny) {
      if (dist < 0.0f) return false;
      continue;
    }
    const float t = dist / denom;
    if (denom < 0.0f) {
      if (t > t_in) t_in = t, face = i;
    } else {
      t_out = std::min(t_out, t);
    }
  }
  if (face < 0 || t_in > t_out || t_in <= t_min || t_in >= t_max) return false;
  hit->t = t_in;
  hit->p_l = p + t_in * d;
  hit->n_l = Normalized(planes[face].n);
  return true;
}

bool IntersectBox(const Primitive& b, Vec3 p, Vec3 d, float t_min, float t_max, Hit* hit) {
  const float h[3] = {b.half.x, b.half.y, b.half.z}, o[3] = {p.x, p.y, p.z};
  const float dir[3] = {d.x, d.y, d.z};
  float t_in = t_min, t_out = t_max;
  int face = -1;
  for (int i = 0; i < 3; ++i) {  // slabs
    if (std::abs(dir[i]) < kTiny) {
      if (std::abs(o[i]) > h[i]) return false;
      continue;
    }
    const float inv = 1.0f / dir[i];
    float t0 = (-h[i] - o[i]) * inv, t1 = (h[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) t_in = t0, face = i;
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return false;
  }
  if (face < 0) return false;  // starts inside, or entered before t_min
  hit->t = t_in;
  hit->p_l = p + t_in * d;
  const float sign = dir[face] > 0.0f ? -1.0f : 1.0f;
  hit->n_l = {face == 0 ? sign : 0.0f, face == 1 ? sign : 0.0f, face == 2 ? sign : 0.0f};
  return true;
}

/// Triangular prism: ridge along local x at z = +h.z, eaves at y = +-h.y, z = -h.z.
bool IntersectGable(const Primitive& g, Vec3 p, Vec3 d, float t_min, float t_max, Hit* hit) {
  const Vec3 h = g.half;
  const float a = 1.0f / h.y, c = 0.5f / h.z;
  const Plane planes[5] = {{{1, 0, 0}, h.x},
                           {{-1, 0, 0}, h.x},
                           {{0, 0, -1}, h.z},
                           {{0, a, c}, 0.5f},
                           {{0, -a, c}, 0.5f}};
  return ClipConvex(planes, 5, p, d, t_min, t_max, hit);
}

bool IntersectCylinder(const Primitive& cyl, Vec3 p, Vec3 d, float t_min, float t_max, Hit* hit) {
  const float r = cyl.half.x, h = cyl.half.z;
  float best = t_max;
  bool found = false;
  const float a = d.x * d.x + d.y * d.y;
  if (a > kTiny) {
    const float b = p.x * d.x + p.y * d.y, c = p.x * p.x + p.y * p.y - r * r;
    const float disc = b * b - a * c;
    if (disc >= 0.0f) {
      const float t = (-b - std::sqrt(disc)) / a;
      const float z = p.z + t * d.z;
      if (t > t_min && t < best && std::abs(z) <= h) {
        best = t, found = true;
        hit->p_l = p + t * d;
        hit->n_l = Normalized({hit->p_l.x, hit->p_l.y, 0.0f});
      }
    }
  }
  if (std::abs(d.z) > kTiny) {
    const float zc = d.z < 0.0f ? h : -h;  // the cap the ray can enter
    const float t = (zc - p.z) / d.z;
    const Vec3 q = p + t * d;
    if (t > t_min && t < best && q.x * q.x + q.y * q.y <= r * r) {
      best = t, found = true;
      hit->p_l = q;
      hit->n_l = {0.0f, 0.0f, zc > 0.0f ? 1.0f : -1.0f};
    }
  }
  hit->t = best;
  return found;
}

/// Foliage is a shell with leaf gaps: where this is true, the surface point (unit-sphere
/// coordinates q) is a gap and the ray goes on. Fixed on the object, so views agree.
bool LeafGap(const NoiseTable& noise, std::uint32_t seed, Vec3 q) {
  const float o = static_cast<float>(seed & 1023u);
  return noise.Value(9.0f * q.x + 5.3f * q.z + o, 9.0f * q.y - 7.1f * q.z) < -0.45f;
}

bool IntersectEllipsoid(const Primitive& e, const NoiseTable& noise, Vec3 p, Vec3 d, float t_min,
                        float t_max, Hit* hit) {
  const Vec3 r = e.inv_half;
  const Vec3 q{p.x * r.x, p.y * r.y, p.z * r.z}, v{d.x * r.x, d.y * r.y, d.z * r.z};
  const float a = Dot(v, v), b = Dot(q, v), c = Dot(q, q) - 1.0f;
  const float disc = b * b - a * c;
  if (disc < 0.0f) return false;
  const float root = std::sqrt(disc);
  const bool leafy = e.material == Material::kFoliage;
  for (const float sign : {-1.0f, 1.0f}) {  // the near side, then (through a gap) the far side
    const float t = (-b + sign * root) / a;
    if (t <= t_min) continue;
    if (t >= t_max) return false;
    const Vec3 s = q + t * v;
    if (leafy && LeafGap(noise, e.seed, s)) continue;
    hit->t = t;
    hit->p_l = p + t * d;
    hit->n_l = Normalized({s.x * r.x, s.y * r.y, s.z * r.z});
    if (sign > 0.0f) hit->n_l = -1.0f * hit->n_l;  // inside of the crown, facing the ray
    return true;
  }
  return false;
}

bool IntersectBillboard(const Primitive& w, const NoiseTable& noise, Vec3 p, Vec3 d, float t_min,
                        float t_max, float footprint_per_t, Hit* hit) {
  if (std::abs(d.y) < kTiny) return false;
  const float t = -p.y / d.y;
  if (t <= t_min || t >= t_max) return false;
  const Vec3 q = p + t * d;
  if (q.x < 0.0f || q.x > w.half.x || q.z < 0.0f) return false;
  const float along = q.x + w.along0;
  if (q.z > w.half.z - w.top_amp - 0.6f &&
      q.z > BillboardTop(w, noise, along, t * footprint_per_t)) {
    return false;
  }
  hit->t = t;
  hit->p_l = {along, q.y, q.z};
  hit->n_l = {0.0f, d.y > 0.0f ? -1.0f : 1.0f, 0.0f};
  return true;
}

}  // namespace

float BillboardTop(const Primitive& p, const NoiseTable& noise, float along, float footprint) {
  // A row of round tree crowns (one per 6 m cell, random height and radius) with leafy noise.
  constexpr float kCell = 6.0f;
  const int k = FloorInt(along * (1.0f / kCell));
  float top = 0.0f;
  for (int i = k - 1; i <= k + 1; ++i) {
    const std::uint32_t h = CellHash(p.seed, i, 0x70b);
    const float r = Lerp(2.0f, 5.5f, ByteUnit(h, 0));
    const float dx = along - (static_cast<float>(i) + Lerp(0.3f, 0.7f, ByteUnit(h, 1))) * kCell;
    if (std::abs(dx) >= r) continue;
    const float crown =
        p.half.z + p.top_amp * Lerp(-1.0f, 0.8f, ByteUnit(h, 2)) - r + std::sqrt(r * r - dx * dx);
    top = std::max(top, crown);
  }
  const float offset = static_cast<float>(p.seed & 1023u) * 0.37f;
  return std::max(top, p.half.z - p.top_amp) +
         0.6f * noise.Fbm(along + offset, 3.1f * offset, footprint, 2.0f, 2, 0.6f);
}

bool IntersectLocal(const Primitive& p, const NoiseTable& noise, Vec3 pl, Vec3 d, float t_min,
                    float t_max, float pixel_angle, Hit* hit) {
  const Vec3 dl = p.M * d;
  bool found = false;
  switch (p.shape) {
    case Shape::kBox:
      found = IntersectBox(p, pl, dl, t_min, t_max, hit);
      break;
    case Shape::kGable:
      found = IntersectGable(p, pl, dl, t_min, t_max, hit);
      break;
    case Shape::kCylinder:
      found = IntersectCylinder(p, pl, dl, t_min, t_max, hit);
      break;
    case Shape::kEllipsoid:
      found = IntersectEllipsoid(p, noise, pl, dl, t_min, t_max, hit);
      break;
    case Shape::kBillboard:
      found = IntersectBillboard(p, noise, pl, dl, t_min, t_max, pixel_angle * Norm(d), hit);
      break;
  }
  if (found) hit->n = TransposeTimes(p.M, hit->n_l);
  return found;
}

void FinishPrimitive(Primitive* p) {
  const Vec3 h = p->half;
  // Local-frame corners of a conservative box, rotated to the world.
  Vec3 lo_l{-h.x, -h.y, -h.z}, hi_l{h.x, h.y, h.z};
  if (p->shape == Shape::kCylinder) lo_l = {-h.x, -h.x, -h.z}, hi_l = {h.x, h.x, h.z};
  if (p->shape == Shape::kBillboard) {
    lo_l = {0.0f, -0.01f, 0.0f};
    hi_l = {h.x, 0.01f, h.z + 1.5f * p->top_amp};
  }
  p->inv_half = {h.x > 0.0f ? 1.0f / h.x : 0.0f, h.y > 0.0f ? 1.0f / h.y : 0.0f,
                 h.z > 0.0f ? 1.0f / h.z : 0.0f};
  const float inf = std::numeric_limits<float>::max();
  p->lo = {inf, inf, inf};
  p->hi = {-inf, -inf, -inf};
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner{i & 1 ? hi_l.x : lo_l.x, i & 2 ? hi_l.y : lo_l.y, i & 4 ? hi_l.z : lo_l.z};
    const Vec3 w = p->c + TransposeTimes(p->M, corner);
    p->lo = {std::min(p->lo.x, w.x), std::min(p->lo.y, w.y), std::min(p->lo.z, w.z)};
    p->hi = {std::max(p->hi.x, w.x), std::max(p->hi.y, w.y), std::max(p->hi.z, w.z)};
  }
  p->sphere_c = p->c + TransposeTimes(p->M, 0.5f * (lo_l + hi_l));
  const Vec3 half_diag = 0.5f * (hi_l - lo_l);
  p->sphere_r2 = Dot(half_diag, half_diag);
  // Round shapes have tighter spheres than their boxes (0.1 % margin for rounding): fewer rays
  // reach the exact intersection test.
  if (p->shape == Shape::kEllipsoid) {
    const float r = 1.001f * std::max({h.x, h.y, h.z});
    p->sphere_r2 = std::min(p->sphere_r2, r * r);
  } else if (p->shape == Shape::kCylinder) {
    p->sphere_r2 = std::min(p->sphere_r2, 1.002f * (h.x * h.x + h.z * h.z));
  }
}

}  // namespace furrow::sim

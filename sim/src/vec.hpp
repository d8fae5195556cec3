// Small float vector and matrix types for the per-pixel renderer loops (geometry crossing the
// module boundary stays in furrow::Pose, double precision).
#pragma once

#include <cmath>

namespace furrow::sim {

inline constexpr float kPiF = 3.14159265f;  ///< pi in the renderer's single precision

struct Vec3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(float s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline float Dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline float Norm(Vec3 a) {
  return std::sqrt(Dot(a, a));
}
inline Vec3 Normalized(Vec3 a) {
  return (1.0f / Norm(a)) * a;
}

/// Rows r0, r1, r2: a rotation from world to a local frame, p_l = M * p_w.
struct Mat3 {
  Vec3 r0{1, 0, 0}, r1{0, 1, 0}, r2{0, 0, 1};
};

inline Vec3 operator*(const Mat3& m, Vec3 v) {
  return {Dot(m.r0, v), Dot(m.r1, v), Dot(m.r2, v)};
}
/// M^T v: local back to world.
inline Vec3 TransposeTimes(const Mat3& m, Vec3 v) {
  return v.x * m.r0 + v.y * m.r1 + v.z * m.r2;
}
/// World-to-local rotation of a frame turned by `yaw` radians about the world z axis.
inline Mat3 YawFrame(float yaw) {
  const float c = std::cos(yaw), s = std::sin(yaw);
  return Mat3{{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
}

inline float Saturate(float x) {
  return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
}
inline float Lerp(float a, float b, float t) {
  return a + (b - a) * t;
}
inline float Smooth(float t) {
  return t * t * (3.0f - 2.0f * t);
}
/// floor() as an int, without the libm call (|x| < 2^31).
inline int FloorInt(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

}  // namespace furrow::sim

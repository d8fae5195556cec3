#include "sensor.hpp"

#include <algorithm>
#include <cmath>

#include "noise.hpp"
#include "rows.hpp"

namespace furrow::sim {
namespace {

constexpr int kMaxHalfSamples = 8;  // per half exposure; longer smears are undersampled

struct Flow {
  float du = 0.0f, dv = 0.0f;
};

/// Image motion of the point seen along `ray` (unit z) at depth z (0: at infinity) to a camera
/// at T_o_c; zero when the point falls behind that camera.
Flow FlowTo(const Eigen::Matrix3f& R_o_c, const Eigen::Vector3f& t_o_c, const StereoCamera& cam,
            const Eigen::Vector3f& ray, float z) {
  const Eigen::Vector3f q = z > 0.0f ? Eigen::Vector3f(R_o_c * (z * ray) + t_o_c) : R_o_c * ray;
  if (q.z() < 1e-3f) return {};
  const auto fx = static_cast<float>(cam.fx), fy = static_cast<float>(cam.fy);
  return {fx * (q.x() / q.z() - ray.x()), fy * (q.y() / q.z() - ray.y())};
}

/// Bilinear sample, coordinates clamped to the image (at least 2x2 pixels).
float Bilinear(const cv::Mat& image, float x, float y) {
  x = std::clamp(x, 0.0f, static_cast<float>(image.cols - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(image.rows - 1));
  const int x0 = std::min(static_cast<int>(x), image.cols - 2), x1 = x0 + 1;
  const int y0 = std::min(static_cast<int>(y), image.rows - 2), y1 = y0 + 1;
  const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
  const float* r0 = image.ptr<float>(y0);
  const float* r1 = image.ptr<float>(y1);
  const float top = r0[x0] + ax * (r0[x1] - r0[x0]);
  const float bottom = r1[x0] + ax * (r1[x1] - r1[x0]);
  return top + ay * (bottom - top);
}

/// Mean radiance over one half of the exposure: along the segment from (x, y) (the middle) to
/// (x, y) - f (that half's end), one sample per started pixel of length (a shorter one: its
/// midpoint, bilinear).
float AlongHalf(const cv::Mat& radiance, int x, int y, Flow f) {
  const float length = std::sqrt(f.du * f.du + f.dv * f.dv);
  const int n = std::min(kMaxHalfSamples, 1 + static_cast<int>(length));
  float sum = 0.0f;
  for (int k = 0; k < n; ++k) {
    const float w = (static_cast<float>(k) + 0.5f) / static_cast<float>(n);
    sum += Bilinear(radiance, static_cast<float>(x) - w * f.du, static_cast<float>(y) - w * f.dv);
  }
  return sum / static_cast<float>(n);
}

/// Pose at t_i + dt_s: constant velocity towards the neighbour on dt's side (the other one at
/// the trajectory's ends).
Pose PoseAt(const Trajectory& T_w_c, std::size_t i, double dt_s) {
  const std::size_t n = T_w_c.size();
  if (n < 2 || dt_s == 0.0) return T_w_c[i].pose;
  const bool later = dt_s > 0.0 ? i + 1 < n : i == 0;
  const std::size_t j = later ? i + 1 : i - 1;
  const double s = dt_s / (T_w_c[j].t_s - T_w_c[i].t_s);
  return Pose::Interpolate(T_w_c[i].pose, T_w_c[j].pose, s);
}

/// Approximately Gaussian noise from a hash: the sum of its four bytes, centred (std. dev. 147.8).
float NoiseSample(std::uint32_t h) {
  const int sum = static_cast<int>((h & 255u) + ((h >> 8) & 255u) + ((h >> 16) & 255u) + (h >> 24));
  return static_cast<float>(sum - 510);
}

}  // namespace

cv::Mat Expose(const cv::Mat& radiance, const ExposureSettings& s, int threads) {
  cv::Mat out(radiance.size(), CV_8UC1);
  const float cx = 0.5f * static_cast<float>(radiance.cols - 1);
  const float cy = 0.5f * static_cast<float>(radiance.rows - 1);
  const float inv_r2 = 1.0f / (cx * cx + cy * cy);
  const float g = 255.0f * s.gain;
  ForRows(radiance.rows, threads, [&](int y) {
    const float* r = radiance.ptr<float>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    const float dy2 = (static_cast<float>(y) - cy) * (static_cast<float>(y) - cy);
    for (int x = 0; x < radiance.cols; ++x) {
      float v = g * r[x];
      if (s.vignetting > 0.0f) {
        const float dx = static_cast<float>(x) - cx;
        v = g * (1.0f - s.vignetting * (dx * dx + dy2) * inv_r2) * r[x];
      }
      float sigma = s.noise_sigma;
      if (s.shot_noise_gain > 0.0f)
        sigma = std::sqrt(sigma * sigma + s.shot_noise_gain * std::max(v, 0.0f));
      if (sigma > 0.0f) v += (sigma / 147.8f) * NoiseSample(Hash(s.seed, x, y));
      o[x] = static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
    }
  });
  return out;
}

void MotionBlur(const cv::Mat& radiance, const cv::Mat& depth, const StereoCamera& camera,
                const Pose& T_s_c, const Pose& T_e_c, int threads, cv::Mat* out) {
  out->create(radiance.size(), CV_32FC1);
  const Eigen::Matrix3f R_s = T_s_c.rotation().cast<float>(), R_e = T_e_c.rotation().cast<float>();
  const Eigen::Vector3f t_s = T_s_c.translation().cast<float>();
  const Eigen::Vector3f t_e = T_e_c.translation().cast<float>();
  const auto fx = static_cast<float>(camera.fx), fy = static_cast<float>(camera.fy);
  const auto cx = static_cast<float>(camera.cx), cy = static_cast<float>(camera.cy);
  ForRows(radiance.rows, threads, [&](int y) {
    const float* z = depth.ptr<float>(y);
    float* o = out->ptr<float>(y);
    for (int x = 0; x < radiance.cols; ++x) {
      const Eigen::Vector3f ray((static_cast<float>(x) - cx) / fx,
                                (static_cast<float>(y) - cy) / fy, 1.0f);
      o[x] = 0.5f * (AlongHalf(radiance, x, y, FlowTo(R_s, t_s, camera, ray, z[x])) +
                     AlongHalf(radiance, x, y, FlowTo(R_e, t_e, camera, ray, z[x])));
    }
  });
}

std::pair<Pose, Pose> ExposureEnds(const Trajectory& T_w_c, std::size_t index, double exposure_s) {
  const Pose& T_w_m = T_w_c[index].pose;
  return {PoseAt(T_w_c, index, -0.5 * exposure_s).Inverse() * T_w_m,
          PoseAt(T_w_c, index, 0.5 * exposure_s).Inverse() * T_w_m};
}

double ExposureDrift(const SensorModel& model, std::uint32_t seed, double t_s) {
  if (model.exposure_drift == 0.0) return 0.0;
  constexpr double kPeriods[3] = {1.0, 0.413, 0.171}, kWeights[3] = {0.55, 0.3, 0.15};
  constexpr double kTwoPi = 6.283185307179586;
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double phase = kTwoPi * static_cast<double>(Unit(Hash(seed, k, 0x64726674)));
    s += kWeights[k] *
         std::sin(kTwoPi * t_s / (kPeriods[k] * model.exposure_drift_period_s) + phase);
  }
  return model.exposure_drift * s;
}

}  // namespace furrow::sim

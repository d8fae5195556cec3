// The sensor effects of furrow/sim/sensor_model.hpp on one rendered image: exposure (gain,
// vignetting, shot and read noise, 8-bit quantisation), the motion blur of the exposure time and
// the smooth auto-exposure drift. Every pixel is a pure function of its inputs and a hash seed;
// rows are split over threads (rows.hpp) without changing the result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <utility>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/core/trajectory.hpp"
#include "furrow/sim/sensor_model.hpp"

namespace furrow::sim {

struct ExposureSettings {
  float gain = 1.0f;             ///< overall gain of this image (drift, jitter, left/right ratio)
  float noise_sigma = 0.0f;      ///< read noise, gray levels
  float shot_noise_gain = 0.0f;  ///< gray levels per electron (variance = gain * signal)
  float vignetting = 0.0f;       ///< brightness lost at the corners
  std::uint32_t seed = 0;        ///< noise hash seed of this image
};

/// 8-bit image: 255 * gain * (1 - k r^2) * radiance plus read and shot noise (approximately
/// Gaussian: a sum of four hashed bytes), rounded and clamped. r = 1 at the image corners.
cv::Mat Expose(const cv::Mat& radiance, const ExposureSettings& s, int threads);

/// Motion blur of an exposure: out(x) is the mean of radiance along the path a scene point seen
/// at x takes from the exposure's start to its end (piecewise linear through x at the middle),
/// from the depth (CV_32FC1 Z, 0 = sky, moved by the rotation only) and the camera poses at the
/// start and end relative to the middle, T_s_c and T_e_c. Uses each pixel's own motion.
void MotionBlur(const cv::Mat& radiance, const cv::Mat& depth, const StereoCamera& camera,
                const Pose& T_s_c, const Pose& T_e_c, int threads, cv::Mat* out);

/// T_s_c and T_e_c of the exposure of frame `index` lasting exposure_s, the pose at t -+ T/2
/// interpolated on the trajectory (constant velocity between neighbouring frames).
std::pair<Pose, Pose> ExposureEnds(const Trajectory& T_w_c, std::size_t index, double exposure_s);

/// The smooth auto-exposure drift, the log gain at time t_s: a weighted sum of three slow
/// sinusoids (periods 1, 0.41 and 0.17 times exposure_drift_period_s, seeded phases, weights
/// summing to 1), so its magnitude never exceeds exposure_drift.
double ExposureDrift(const SensorModel& model, std::uint32_t seed, double t_s);

}  // namespace furrow::sim

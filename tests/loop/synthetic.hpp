// Synthetic stereo observations for the loop tests: world landmarks with random 256-bit
// descriptors, seen by a rectified stereo camera at a known pose, with keypoint noise drawn from
// the same model the detector assumes (pixel sigma x 1.2^octave on u and v, disparity sigma).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/vocab/descriptor.hpp"
#include "support/test_camera.hpp"

namespace furrow::loop::test {

inline StereoCamera TestCamera() {
  return furrow::testing::HalfScaleSimCamera();
}

struct Landmark {
  Eigen::Vector3d p_w;
  vocab::Descriptor descriptor;
  int octave = 0;
};

inline vocab::Descriptor RandomDescriptor(std::mt19937_64& rng) {
  return {rng(), rng(), rng(), rng()};
}

inline vocab::Descriptor Flip(vocab::Descriptor d, int flips, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> bit(0, 255);
  for (int i = 0; i < flips; ++i) {
    const int b = bit(rng);
    d[static_cast<std::size_t>(b / 64)] ^= std::uint64_t{1} << (b % 64);
  }
  return d;
}

/// n landmarks in the box [lo, hi] (world frame), octaves 0..max_octave.
inline std::vector<Landmark> MakeLandmarks(int n, const Eigen::Vector3d& lo,
                                           const Eigen::Vector3d& hi, int max_octave,
                                           std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> oct(0, max_octave);
  std::vector<Landmark> out(static_cast<std::size_t>(n));
  for (Landmark& l : out) {
    l.p_w = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    l.descriptor = RandomDescriptor(rng);
    l.octave = oct(rng);
  }
  return out;
}

struct ObserveOptions {
  double sigma_px = 0.0;            ///< keypoint noise at octave 0 (x 1.2^octave), pixels
  double sigma_disparity_px = 0.0;  ///< disparity noise, pixels
  int flips = 6;                    ///< descriptor bits flipped per observation
  double min_depth_m = 0.5, max_depth_m = 40.0;
};

/// Stereo features of the landmarks visible from T_w_c, in a shuffled order.
inline frontend::StereoFeatures Observe(const std::vector<Landmark>& landmarks,
                                        const StereoCamera& camera, const Pose& T_w_c,
                                        const ObserveOptions& options, std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const Pose T_c_w = T_w_c.Inverse();
  std::vector<std::size_t> order(landmarks.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  frontend::StereoFeatures f;
  std::vector<vocab::Descriptor> left, right;
  for (std::size_t i : order) {
    const Landmark& l = landmarks[i];
    const Eigen::Vector3d p_c = T_c_w * l.p_w;
    if (p_c.z() < options.min_depth_m || p_c.z() > options.max_depth_m) continue;
    const auto uv = camera.Project(p_c);
    if (!uv || !camera.InImage(*uv, 20.0)) continue;
    const double s = std::pow(1.2, l.octave);
    const double u = uv->x() + options.sigma_px * s * n01(rng);
    const double v = uv->y() + options.sigma_px * s * n01(rng);
    const double d = camera.Bf() / p_c.z() + options.sigma_disparity_px * n01(rng);
    if (d <= 0.1) continue;
    cv::KeyPoint kl(static_cast<float>(u), static_cast<float>(v), static_cast<float>(31.0 * s));
    kl.octave = l.octave;
    cv::KeyPoint kr = kl;
    kr.pt.x = static_cast<float>(u - d);
    f.left.push_back(kl);
    f.right.push_back(kr);
    f.disparity.push_back(d);
    f.points_c.push_back(p_c);
    left.push_back(Flip(l.descriptor, options.flips, rng));
    right.push_back(Flip(l.descriptor, options.flips, rng));
  }
  f.left_descriptors = vocab::DescriptorsToMat(left);
  f.right_descriptors = vocab::DescriptorsToMat(right);
  return f;
}

inline double Deg(double rad) {
  return rad * 180.0 / M_PI;
}

}  // namespace furrow::loop::test

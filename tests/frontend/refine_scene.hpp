// Synthetic scenes for the stereo pose refinement tests: points seen from a known pose, observed
// with stereo noise of known covariance (refine_test.cpp, refine_nees_test.cpp).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/frontend/refine.hpp"
#include "support/synthetic_scene.hpp"
#include "support/test_camera.hpp"

namespace furrow::frontend::testing {

using furrow::testing::Scene;
using furrow::testing::TestCamera;

inline Eigen::Vector3d Triangulate(const StereoCamera& camera, const Eigen::Vector3d& z) {
  return *camera.BackProject(z.head<2>(), z.x() - z.z());
}

/// n points at depths 2..max_depth seen from a camera within 0.08 rad and 0.4 m of m's origin.
inline Scene MakeScene(std::size_t n, double max_depth, std::mt19937_64& rng) {
  return furrow::testing::MakeScene(TestCamera(), n, {2.0, max_depth, 0.08, 0.4}, rng);
}

/// Observations of the scene: current measurements with std. dev. sigma_c (x octave scale), and
/// points triangulated from keyframe measurements with sigma_kf (0: exact points); `noise` 0
/// makes every measurement exact while keeping the sigmas.
inline std::vector<StereoObservation> Observe(const Scene& scene, double sigma_c, double sigma_kf,
                                              std::mt19937_64& rng, double noise = 1.0) {
  const StereoCamera camera = TestCamera();
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_int_distribution<int> octave(0, 2);
  const Pose T_c_m = scene.T_m_c.Inverse();
  std::vector<StereoObservation> observations;
  for (const Eigen::Vector3d& p_m : scene.p_m) {
    StereoObservation obs;
    const double scale_c = std::pow(1.2, octave(rng)), scale_kf = std::pow(1.2, octave(rng));
    const Eigen::Vector3d noise_c = noise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    const Eigen::Vector3d noise_kf = noise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    obs.cov_z = std::pow(sigma_c * scale_c, 2) * Eigen::Matrix3d::Identity();
    obs.z = ProjectStereo(camera, T_c_m * p_m) + sigma_c * scale_c * noise_c;
    obs.p_m = p_m;
    if (sigma_kf > 0.0) {
      obs.p_m = Triangulate(camera, ProjectStereo(camera, p_m) + sigma_kf * scale_kf * noise_kf);
      obs.cov_p_m = StereoPointCovariance(
          camera, obs.p_m, std::pow(sigma_kf * scale_kf, 2) * Eigen::Matrix3d::Identity());
    }
    observations.push_back(obs);
  }
  return observations;
}

}  // namespace furrow::frontend::testing

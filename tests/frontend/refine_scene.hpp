// Synthetic scenes for the stereo pose refinement tests: points seen from a known pose, observed
// with stereo noise of known covariance (refine_test.cpp, refine_nees_test.cpp).
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/frontend/refine.hpp"

namespace furrow::frontend::testing {

inline StereoCamera TestCamera() {
  StereoCamera camera;
  camera.fx = camera.fy = 500.0;
  camera.cx = 320.0;
  camera.cy = 240.0;
  camera.baseline_m = 0.2;
  camera.width = 640;
  camera.height = 480;
  return camera;
}

inline Eigen::Vector3d Triangulate(const StereoCamera& camera, const Eigen::Vector3d& z) {
  return *camera.BackProject(z.head<2>(), z.x() - z.z());
}

struct Scene {
  Pose T_m_c;                        ///< truth
  std::vector<Eigen::Vector3d> p_m;  ///< true points in m
};

inline Scene MakeScene(std::size_t n, double max_depth, std::mt19937_64& rng) {
  const StereoCamera camera = TestCamera();
  std::uniform_real_distribution<double> u(0.0, camera.width), v(0.0, camera.height),
      depth(2.0, max_depth), angle(-0.08, 0.08), shift(-0.4, 0.4);
  Scene scene;
  scene.T_m_c = Pose(ExpSO3(Eigen::Vector3d(angle(rng), angle(rng), angle(rng))),
                     Eigen::Vector3d(shift(rng), shift(rng), shift(rng)));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d uv(u(rng), v(rng));
    scene.p_m.push_back(scene.T_m_c * camera.BackProjectDepth(uv, depth(rng)));
  }
  return scene;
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

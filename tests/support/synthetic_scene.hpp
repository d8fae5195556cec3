// A synthetic scene for geometry tests: a camera at a random pose near the origin of frame m,
// and points seen by it at random pixels and depths, with their exact pixels.
#pragma once

#include <random>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"

namespace furrow::testing {

struct SceneOptions {
  double min_depth_m = 2.0, max_depth_m = 30.0;  ///< depth of the points in the camera
  double max_angle_rad = 0.1;                    ///< each rotation-vector component within +-
  double max_shift_m = 0.5;                      ///< each translation component within +-
};

struct Scene {
  Pose T_m_c;                          ///< the camera in frame m (truth)
  std::vector<Eigen::Vector3d> p_m;    ///< the points in frame m
  std::vector<Eigen::Vector2d> pixel;  ///< each point's exact left-image pixel
};

inline Scene MakeScene(const StereoCamera& camera, std::size_t n, const SceneOptions& options,
                       std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, camera.width), v(0.0, camera.height),
      depth(options.min_depth_m, options.max_depth_m),
      angle(-options.max_angle_rad, options.max_angle_rad),
      shift(-options.max_shift_m, options.max_shift_m);
  Scene scene;
  scene.T_m_c = Pose(ExpSO3(Eigen::Vector3d(angle(rng), angle(rng), angle(rng))),
                     Eigen::Vector3d(shift(rng), shift(rng), shift(rng)));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d uv(u(rng), v(rng));
    scene.p_m.push_back(scene.T_m_c * camera.BackProjectDepth(uv, depth(rng)));
    scene.pixel.push_back(uv);
  }
  return scene;
}

}  // namespace furrow::testing

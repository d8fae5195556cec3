// The ray caster: one ray per pixel through its centre (the ground plane, then the object groups
// binned to its tile, nearest first), shaded from world-coordinate textures; pixels on a visible
// silhouette (an object or the horizon) are re-shaded as the mean of four rotated-grid
// sub-samples. Rows are split over threads in fixed interleaved chunks; every pixel is a pure
// function of the world and the pose, so the output does not depend on the thread count.
#pragma once

#include <opencv2/core.hpp>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "world.hpp"

namespace furrow::sim {

/// The working images of one render, reusable from call to call (fresh ones each frame cost
/// page faults): pass-one radiance (CV_32FC1, antialiased in place) and surface ids (CV_32SC1),
/// and the silhouette mask (CV_8UC1).
struct RenderBuffers {
  cv::Mat radiance, ids, edges;
};

class Renderer {
 public:
  /// `world` must outlive the renderer. threads >= 1.
  Renderer(const World& world, const StereoCamera& camera, int threads);

  /// Radiance (CV_32FC1, about [0, 1]) seen by a camera at T_w_c, left in buffers->radiance
  /// until the next call with those buffers; when not null, depth (CV_32FC1, Z in metres, 0 for
  /// sky) and surface (CV_8UC1: 0 sky, 1 ground, 2 object).
  void Render(const Pose& T_w_c, RenderBuffers* buffers, cv::Mat* depth, cv::Mat* surface) const;

 private:
  const World& world_;
  StereoCamera camera_;
  int threads_;
};

}  // namespace furrow::sim

// The rectified stereo camera of the tests: an ideal pinhole with the principal point at the
// image centre, square pixels and the given baseline (defaults: VGA, 500 px, 0.2 m).
#pragma once

#include "furrow/core/stereo_camera.hpp"

namespace furrow::testing {

inline StereoCamera TestCamera(int width = 640, int height = 480, double f_px = 500.0,
                               double baseline_m = 0.2) {
  StereoCamera camera;
  camera.fx = camera.fy = f_px;
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  camera.baseline_m = baseline_m;
  camera.width = width;
  camera.height = height;
  return camera;
}

/// The simulator's camera at scale 0.5 (512x272, 290 px, 0.21 m).
inline StereoCamera HalfScaleSimCamera() {
  return TestCamera(512, 272, 290.0, 0.21);
}

}  // namespace furrow::testing

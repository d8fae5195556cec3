// Stage 6 of the loop detector: the geometric check of a (query, match) pair of entries.
// Improved (GEOM_EXHAUSTIVE_STEREO done right, ALGORITHM.md 6.1-6.4): 4-way matching, points of
// the match triangulated in a depth band, RANSAC over AP3P with rectified intrinsics (threshold
// x s^octave, seeded), then Gauss-Newton on the query's stereo reprojection (frontend
// RefineStereoPose) giving T_m_q and its information. Faithful: SLD's plain iterative PnP on all
// points. Mono: DLoopDetector's fundamental-matrix RANSAC on left-left ratio matches.
#pragma once

#include <cstdint>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/loop/matching.hpp"
#include "furrow/loop/result.hpp"

namespace furrow::loop {

struct GeometryResult {
  bool ok = false;                          ///< the pair passed
  bool has_pose = false;                    ///< T_m_q computed (not in mono mode)
  Pose T_m_q;                               ///< query camera in the match camera
  Matrix6d information = Matrix6d::Zero();  ///< result.hpp tangent; zero in faithful mode
  std::vector<PointMatch> inliers;          ///< the points supporting T_m_q
  GeometryDiagnostics diag;
};

/// RANSAC PnP + refinement (improved mode) of match points against query pixels.
struct PnpOutcome {
  bool ok = false;
  Pose T_m_q;
  Matrix6d information = Matrix6d::Zero();
  std::vector<int> inliers;  ///< indices into the input points
  int ransac_inliers = 0;
  double rms_px = 0.0;
};
PnpOutcome RansacPnp(const std::vector<PointMatch>& points, const EntryFeatures& query,
                     const StereoCamera& camera, const GeometryConfig& config, std::uint64_t seed);

/// The full check; `seed` makes RANSAC reproducible (the detector derives it from the query).
GeometryResult VerifyPair(const EntryFeatures& query, const EntryFeatures& match,
                          const StereoCamera& camera, const GeometryConfig& config, Mode mode,
                          std::uint64_t seed);

}  // namespace furrow::loop

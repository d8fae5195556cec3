// Stage 6a of the geometric check (ALGORITHM.md 5.1-5.3): the stereo features a database entry
// keeps, DLoopDetector's ratio matching, the 4-way intersection and the triangulation of the
// match keyframe's points with the rectified camera, in the match's left camera frame (metres).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "furrow/core/stereo_camera.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/vocab/descriptor.hpp"

namespace furrow::loop {

/// One stereo pair of a keyframe: left and right pixel (level 0) and the left octave.
struct StereoKeypoint {
  float u_left = 0.0f, v_left = 0.0f;
  float u_right = 0.0f, v_right = 0.0f;
  int octave = 0;
};

/// What the detector stores per entry: index m is one left/right pair.
struct EntryFeatures {
  std::vector<StereoKeypoint> keypoints;
  vocab::Descriptors left, right;
  std::size_t size() const { return keypoints.size(); }
};
/// Compact copy of a keyframe's stereo-matched features.
EntryFeatures MakeEntryFeatures(const frontend::StereoFeatures& features);

/// A correspondence from an index of the match entry to one of the query.
struct Match {
  int match_index = 0;
  int query_index = 0;
  int distance = 0;  ///< Hamming, bits
};
/// DLD getMatches_neighratio: for each `from` descriptor the nearest `to` one, accepted when
/// d1 <= ratio * d2 (a unique candidate passes; d2 = 0 fails). When two take the same `to`, the
/// nearer stays and the other is dropped (not reconsidered). Ordered by match_index.
std::vector<Match> RatioMatches(const vocab::Descriptors& from, const vocab::Descriptors& to,
                                double ratio);
/// Pairs (match_index, query_index) present in both lists (the 4-way constraint), O(n).
std::vector<Match> IntersectMatches(const std::vector<Match>& left, const std::vector<Match>& right,
                                    int match_size);

/// A match point triangulated in the match camera, with the query pixel it should project to.
struct PointMatch {
  int match_index = 0;
  int query_index = 0;
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov_p_m = Eigen::Matrix3d::Zero();  ///< first-order, from the keypoint sigmas
};
/// Closed-form rectified triangulation Z = fB/(u_l - u_r), v = mean of both rows. Improved:
/// keeps d > 0 and min_depth_m < Z < max_depth_m (doubles). Faithful (SLD): keeps
/// int(min_depth_m) < |X| < int(max_depth_m), the Euclidean norm with int-truncated limits.
/// cov_p_m from pixel_sigma_px x s^octave on (u, v) and disparity_sigma_px on the disparity.
std::vector<PointMatch> TriangulateInBand(const std::vector<Match>& matches,
                                          const EntryFeatures& match, const StereoCamera& camera,
                                          const GeometryConfig& config, Mode mode);

}  // namespace furrow::loop

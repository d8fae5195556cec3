// frontend::Odometry: stereo visual odometry, one rectified frame at a time. Each frame is
// tracked against the reference keyframe's 3D points (constant-velocity prediction, guided
// matching, RANSAC PnP, robust stereo refinement). Output per frame: status, T_w_c of the left
// camera (x right, y down, z forward) in the world of its segment, counts; when the keyframe
// policy fires, the new Keyframe and the OdometryEdge from the previous one (keyframe.hpp).
// The reference is the newest keyframe by default; configured to reach farther (config.hpp
// KeyframeConfig), it is kept while it tracks well, and a frame it no longer tracks is tracked
// against the newest keyframe, which becomes the reference. The edge between two keyframes
// tracked against the same reference is T_ref_prev^-1 T_ref_cur, and its covariance the current
// frame's in the reference: conservative, as the two poses' errors are largely shared (scaling it
// by the share of the motion the edge spans made the edges of the 180 s distinctive run
// overconfident: NEES 18.6 against 6).
// After a tracking loss no pose is reported; the next good frame starts a new segment whose world
// is anchored at the last tracked pose (a guess: no edge links segments). The right image's
// rectification residual is measured on keyframes and corrected online (rectification.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "furrow/core/frame.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/frontend/keyframe.hpp"
#include "furrow/frontend/rectification.hpp"

namespace furrow::frontend {

enum class TrackStatus {
  kOk,             ///< tracked, no keyframe
  kNewKeyframe,    ///< tracked (or the very first frame) and made a keyframe
  kLost,           ///< no pose for this frame; see reason
  kReinitialised,  ///< first good frame after a loss: keyframe of a new segment, no edge
};
const char* ToString(TrackStatus status);

struct TrackCounts {
  int features_left = 0, features_right = 0;  ///< ORB keypoints per image
  int stereo_matches = 0;                     ///< left/right matches with a 3D point
  int tracked = 0;                            ///< guided matches with the keyframe
  int inliers = 0;                            ///< after refinement
};

struct StageTimesMs {
  double extract_left = 0.0, extract_right = 0.0, stereo = 0.0, tracking = 0.0, total = 0.0;
};

struct TrackResult {
  TrackStatus status = TrackStatus::kLost;
  std::string reason;         ///< why lost, or which keyframe criterion fired
  std::optional<Pose> T_w_c;  ///< absent when lost
  int segment = -1;           ///< -1 before the first segment starts
  TrackCounts counts;
  double reprojection_rms_px = 0.0;  ///< inliers' (u_l, v, u_r) residual RMS
  std::optional<Keyframe> keyframe;  ///< when a keyframe was made
  std::optional<OdometryEdge> edge;  ///< with a keyframe that follows one in its segment
  /// The same keyframe's pose as it was measured: in the tracking reference it was tracked
  /// against (prev_id is the reference's id), with the tracking's information. Equal to `edge`
  /// when the reference is the previous keyframe; the pose graph takes this one, since the edges
  /// from one reference are then measured, not composed (`edge` is the chain the loop checks walk).
  std::optional<OdometryEdge> measured;
  StageTimesMs times;
};

class Odometry {
 public:
  /// The camera must be valid (StereoCamera::Validate()).
  Odometry(const StereoCamera& camera, const FrontendConfig& config = {});
  TrackResult Track(const StereoFrame& frame);
  /// Calibration health of the stereo pair so far (config.rectification; rectification.hpp):
  /// the right images are corrected by it before anything else sees them.
  const RectificationHealth& rectification() const { return rectification_.health(); }

 private:
  TrackResult StartSegment(const StereoFrame& frame, StereoFeatures features, TrackResult result);
  TrackResult TrackFrame(const StereoFrame& frame, StereoFeatures features, TrackResult result);
  /// Refines the features' disparities and makes them a keyframe; the segment's reference too
  /// when `reference`.
  Keyframe NewKeyframe(const StereoFrame& frame, StereoFeatures features, const Pose& T_w_c,
                       bool reference = true);
  Pose Predict(double t_s) const;

  StereoCamera camera_;
  FrontendConfig config_;
  RectificationMonitor rectification_;
  /// A keyframe of the current segment tracked against the reference, as an edge needs it.
  struct LastKeyframe {
    std::int64_t id = 0;
    Pose T_ref_kf;  ///< its pose in the reference (identity for the reference itself)
  };
  /// The edge from the last keyframe to a new one at T_ref_c (tracked with `information`).
  OdometryEdge EdgeTo(std::int64_t id, const Pose& T_ref_c, const Matrix6d& information) const;

  std::optional<Keyframe> keyframe_;        ///< reference of the current segment; none when lost
  cv::Mat keyframe_left_, keyframe_right_;  ///< its images, for sub-pixel alignment
  LastKeyframe last_keyframe_;              ///< the newest keyframe of the segment
  /// The newest keyframe when it is not the reference, with its images: the reference falls back
  /// to it when the reference no longer tracks a frame.
  struct Newest {
    Keyframe keyframe;
    cv::Mat left, right;
  };
  std::optional<Newest> newest_;
  std::optional<StampedPose> last_;       ///< last tracked frame
  Vector6d velocity_ = Vector6d::Zero();  ///< Log(T_prev^-1 T_last) per second (body frame)
  int segment_ = -1;
  std::int64_t next_keyframe_id_ = 0;
};

}  // namespace furrow::frontend

// frontend::Odometry: stereo visual odometry, one rectified frame at a time. Each frame is
// tracked against the last keyframe's 3D points (constant-velocity prediction, guided matching,
// RANSAC PnP, robust stereo refinement). Output per frame: status, T_w_c of the left camera
// (x right, y down, z forward) in the world of its segment, counts; when the keyframe policy
// fires, the new Keyframe and the OdometryEdge from the previous one (keyframe.hpp). After a
// tracking loss no pose is reported; the next good frame starts a new segment whose world is
// anchored at the last tracked pose (a guess: no edge links segments). The right image's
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
  /// Refines the features' disparities, makes them the segment's reference keyframe.
  Keyframe NewKeyframe(const StereoFrame& frame, StereoFeatures features, const Pose& T_w_c);
  Pose Predict(double t_s) const;

  StereoCamera camera_;
  FrontendConfig config_;
  RectificationMonitor rectification_;
  std::optional<Keyframe> keyframe_;        ///< reference of the current segment; none when lost
  cv::Mat keyframe_left_, keyframe_right_;  ///< its images, for sub-pixel alignment
  std::optional<StampedPose> last_;         ///< last tracked frame
  Vector6d velocity_ = Vector6d::Zero();    ///< Log(T_prev^-1 T_last) per second (body frame)
  int segment_ = -1;
  std::int64_t next_keyframe_id_ = 0;
};

}  // namespace furrow::frontend

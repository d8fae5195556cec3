#include "furrow/frontend/odometry.hpp"

#include <algorithm>

#include "furrow/core/errors.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/frontend/features.hpp"
#include "tracking.hpp"
#include "tracking_measure.hpp"

namespace furrow::frontend {
namespace {

bool UsableImage(const cv::Mat& image) {
  return !image.empty() && image.type() == CV_8UC1;
}

/// ORB on both images and stereo matching; fills the counts and stage times of `result`.
StereoFeatures ExtractAndMatch(const StereoFrame& frame, const StereoCamera& camera,
                               const FrontendConfig& config, TrackResult* result) {
  Stopwatch watch;
  const FeatureSet left = ExtractOrb(frame.left, config.orb);
  result->times.extract_left = watch.ElapsedMs();
  watch.Restart();
  const FeatureSet right = ExtractOrb(frame.right, config.orb);
  result->times.extract_right = watch.ElapsedMs();
  watch.Restart();
  StereoFeatures stereo = MatchStereo(left, right, frame.left, frame.right, camera, config.stereo);
  result->times.stereo = watch.ElapsedMs();
  result->counts.features_left = static_cast<int>(left.keypoints.size());
  result->counts.features_right = static_cast<int>(right.keypoints.size());
  result->counts.stereo_matches = static_cast<int>(stereo.size());
  return stereo;
}

}  // namespace

const char* ToString(TrackStatus status) {
  switch (status) {
    case TrackStatus::kOk:
      return "ok";
    case TrackStatus::kNewKeyframe:
      return "new keyframe";
    case TrackStatus::kLost:
      return "lost";
    case TrackStatus::kReinitialised:
      return "reinitialised";
  }
  return "unknown";
}

Odometry::Odometry(const StereoCamera& camera, const FrontendConfig& config)
    : camera_(camera), config_(config), rectification_(camera, config.rectification) {
  FURROW_CHECK(camera_.Validate().empty(), "Odometry needs a valid camera: " + camera_.Validate());
}

TrackResult Odometry::Track(const StereoFrame& frame) {
  const Stopwatch watch;
  TrackResult result;
  if (!UsableImage(frame.left) || !UsableImage(frame.right)) {
    keyframe_.reset();
    newest_.reset();
    result.reason = "empty or non 8-bit gray image";
  } else {
    StereoFrame rectified = frame;  // shares the images; the right one resampled if corrected
    rectified.right = rectification_.Correct(frame.right);
    StereoFeatures features = ExtractAndMatch(rectified, camera_, config_, &result);
    const Stopwatch tracking;
    result = keyframe_ ? TrackFrame(rectified, std::move(features), std::move(result))
                       : StartSegment(rectified, std::move(features), std::move(result));
    result.times.tracking = tracking.ElapsedMs();
  }
  result.times.total = watch.ElapsedMs();
  return result;
}

TrackResult Odometry::StartSegment(const StereoFrame& frame, StereoFeatures features,
                                   TrackResult result) {
  const int points = static_cast<int>(features.size());
  if (points < config_.tracking.min_init_points) {
    result.status = TrackStatus::kLost;
    result.reason = "waiting for a good frame: stereo points " + std::to_string(points) + " < " +
                    std::to_string(config_.tracking.min_init_points);
    return result;
  }
  const bool first = segment_ < 0;
  ++segment_;
  Keyframe keyframe = NewKeyframe(frame, std::move(features), last_ ? last_->pose : Pose());
  last_ = StampedPose{frame.t_s, keyframe.T_w_c};
  velocity_.setZero();

  result.status = first ? TrackStatus::kNewKeyframe : TrackStatus::kReinitialised;
  result.reason = first ? "first frame" : "new segment after tracking loss";
  result.T_w_c = keyframe.T_w_c;
  result.segment = segment_;
  result.counts.inliers = points;
  result.keyframe = std::move(keyframe);
  return result;
}

TrackResult Odometry::TrackFrame(const StereoFrame& frame, StereoFeatures features,
                                 TrackResult result) {
  const auto track = [&] {
    return internal::TrackAgainstKeyframe(
        {keyframe_->features, keyframe_left_, keyframe_right_}, {features, frame.left, frame.right},
        keyframe_->T_w_c.Inverse() * Predict(frame.t_s), camera_, config_);
  };
  internal::TrackAttempt attempt = track();
  if (!attempt.ok && newest_ && newest_->keyframe.id == last_keyframe_.id) {
    // The reference no longer tracks this frame: the newest keyframe, nearer, may.
    keyframe_ = std::move(newest_->keyframe);
    keyframe_left_ = newest_->left;
    keyframe_right_ = newest_->right;
    last_keyframe_ = {keyframe_->id, Pose()};
    newest_.reset();
    attempt = track();
  }
  const Pose T_w_kf = keyframe_->T_w_c;
  result.counts.tracked = attempt.tracked;
  result.counts.inliers = attempt.inliers;
  result.reprojection_rms_px = attempt.rms_px;
  const Pose T_w_c = T_w_kf * attempt.T_kf_c;
  const double dt = frame.t_s - last_->t_s;
  const double step_m = (last_->pose.Inverse() * T_w_c).translation().norm();
  std::string lost_reason = attempt.reason;
  if (attempt.ok && dt > 0.0 && step_m > config_.tracking.max_speed_mps * dt) {
    lost_reason =
        "implausible motion: " + std::to_string(step_m) + " m in " + std::to_string(dt) + " s";
  }
  if (!lost_reason.empty()) {
    keyframe_.reset();
    newest_.reset();
    velocity_.setZero();
    result.status = TrackStatus::kLost;
    result.reason = "tracking lost: " + lost_reason;
    return result;
  }
  if (dt > 0.0) velocity_ = (last_->pose.Inverse() * T_w_c).Log() / dt;
  last_ = StampedPose{frame.t_s, T_w_c};
  result.T_w_c = T_w_c;
  result.segment = segment_;
  result.status = TrackStatus::kOk;

  // A new reference when this one tracks badly or is far; a new keyframe at least as often.
  // With a reference reach of no more than the keyframe spacing, every keyframe is a reference.
  const KeyframeConfig& policy = config_.keyframe;
  KeyframeConfig reference_policy = policy;
  reference_policy.max_translation_m =
      std::max(policy.reference_max_translation_m, policy.max_translation_m);
  const KeyframeDecision new_reference =
      DecideKeyframe(attempt.T_kf_c, attempt.inliers, static_cast<int>(keyframe_->features.size()),
                     reference_policy);
  const Pose T_kf_c = last_keyframe_.T_ref_kf.Inverse() * attempt.T_kf_c;
  KeyframeConfig keyframe_policy = config_.keyframe;
  keyframe_policy.min_tracked_fraction = 0.0;
  const KeyframeDecision decision =
      new_reference.create ? new_reference : DecideKeyframe(T_kf_c, 0, 0, keyframe_policy);
  if (!decision.create) return result;
  // A keyframe that tracked with few inliers is a better reference than the old one.
  const bool reference =
      new_reference.create || attempt.inliers < config_.keyframe.reference_min_inliers;
  const std::int64_t id = next_keyframe_id_;
  result.edge = EdgeTo(id, attempt.T_kf_c, attempt.information);
  result.measured = OdometryEdge{keyframe_->id, id, attempt.T_kf_c, attempt.information};
  Keyframe keyframe = NewKeyframe(frame, std::move(features), T_w_c, reference);
  if (!reference) last_keyframe_ = {id, attempt.T_kf_c};
  result.status = TrackStatus::kNewKeyframe;
  result.reason = decision.reason;
  result.keyframe = std::move(keyframe);
  return result;
}

OdometryEdge Odometry::EdgeTo(std::int64_t id, const Pose& T_ref_c,
                              const Matrix6d& information) const {
  const Pose T_prev_c = last_keyframe_.T_ref_kf.Inverse() * T_ref_c;
  if (last_keyframe_.id == keyframe_->id) return {last_keyframe_.id, id, T_prev_c, information};
  // The tangent's translation is in the previous keyframe's frame (keyframe.hpp), the rotation
  // a right perturbation of the current pose, the same for both.
  Matrix6d J = Matrix6d::Identity();
  J.topLeftCorner<3, 3>() = last_keyframe_.T_ref_kf.rotation().transpose();
  return {last_keyframe_.id, id, T_prev_c, J * information * J.transpose()};
}

Keyframe Odometry::NewKeyframe(const StereoFrame& frame, StereoFeatures features, const Pose& T_w_c,
                               bool reference) {
  if (config_.tracking.subpixel_alignment) {
    internal::RefineDisparities(frame.left, frame.right, camera_, config_.tracking, &features);
  }
  rectification_.AddKeyframe(frame.left, frame.right, features, static_cast<long>(frame.index));
  Keyframe keyframe{next_keyframe_id_++, frame.index, frame.t_s, T_w_c, segment_,
                    std::move(features)};
  if (!reference) {
    newest_ = Newest{keyframe, frame.left.clone(), frame.right.clone()};
    return keyframe;
  }
  newest_.reset();
  keyframe_ = keyframe;
  keyframe_left_ = frame.left.clone();
  keyframe_right_ = frame.right.clone();
  last_keyframe_ = {keyframe.id, Pose()};
  return keyframe;
}

Pose Odometry::Predict(double t_s) const {
  const double dt = t_s - last_->t_s;
  if (!(dt > 0.0)) return last_->pose;
  return last_->pose * Pose::Exp(velocity_ * dt);
}

}  // namespace furrow::frontend

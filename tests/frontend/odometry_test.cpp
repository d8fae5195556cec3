// Odometry on synthetic stereo pairs of a textured fronto-parallel plane: a camera sliding
// sideways over it moves the image by whole pixels, so the true motion is known exactly.
// Checks tracking, the keyframe policy and edges, and tracking loss on black, empty and blurred
// frames (no pose reported, a new segment afterwards, no edge across the gap).
#include "furrow/frontend/odometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace furrow::frontend {
namespace {

constexpr double kDepthM = 5.0;   // plane depth
constexpr int kStepPx = 4;        // image shift per frame
constexpr int kDisparityPx = 16;  // fx * b / Z
constexpr double kFx = 400.0;

StereoCamera PlaneCamera() {
  StereoCamera camera;
  camera.fx = camera.fy = kFx;
  camera.cx = 319.5;
  camera.cy = 239.5;
  camera.baseline_m = kDisparityPx * kDepthM / kFx;  // 0.2 m
  camera.width = 640;
  camera.height = 480;
  return camera;
}

/// Blobs at several scales: plenty of ORB corners at every pyramid level.
cv::Mat Texture() {
  cv::RNG rng(42);
  cv::Mat texture(600, 1400, CV_32F, cv::Scalar(0));
  for (const int cell : {4, 8, 16}) {
    cv::Mat small(600 / cell, 1400 / cell, CV_32F);
    rng.fill(small, cv::RNG::UNIFORM, 0.0, 1.0);
    cv::Mat up;
    cv::resize(small, up, texture.size(), 0, 0, cv::INTER_CUBIC);
    texture += up;
  }
  cv::Mat gray;
  texture.convertTo(gray, CV_8U, 255.0 / 3.0);
  return gray;
}

/// Frame k: the left camera at x = k * step * Z / fx metres.
StereoFrame PlaneFrame(const cv::Mat& texture, std::size_t k) {
  const int x0 = 40 + kStepPx * static_cast<int>(k);
  StereoFrame frame;
  frame.index = k;
  frame.t_s = 0.1 * static_cast<double>(k);
  frame.left = texture(cv::Rect(x0, 60, 640, 480)).clone();
  frame.right = texture(cv::Rect(x0 + kDisparityPx, 60, 640, 480)).clone();
  return frame;
}

double TrueX(std::size_t k) {
  return static_cast<double>(k) * kStepPx * kDepthM / kFx;
}

StereoFrame BlackFrame(std::size_t k) {
  StereoFrame frame;
  frame.index = k;
  frame.t_s = 0.1 * static_cast<double>(k);
  frame.left = cv::Mat(480, 640, CV_8U, cv::Scalar(0));
  frame.right = frame.left.clone();
  return frame;
}

TEST(Odometry, TracksACameraSlidingOverAPlane) {
  const cv::Mat texture = Texture();
  Odometry odometry(PlaneCamera());
  for (std::size_t k = 0; k < 10; ++k) {
    const TrackResult r = odometry.Track(PlaneFrame(texture, k));
    ASSERT_TRUE(r.T_w_c.has_value()) << k << ": " << r.reason;
    EXPECT_EQ(r.status, k == 0 ? TrackStatus::kNewKeyframe : TrackStatus::kOk) << r.reason;
    EXPECT_EQ(r.segment, 0);
    EXPECT_NEAR(r.T_w_c->translation().x(), TrueX(k), 2e-3) << k;
    EXPECT_LT(r.T_w_c->translation().tail<2>().norm(), 2e-3) << k;
    EXPECT_LT(r.T_w_c->AngleRad(), 1e-3) << k;
    if (k > 0) {
      EXPECT_GT(r.counts.inliers, 100) << k;
    }
  }
}

TEST(Odometry, MakesAKeyframeWithAnEdgeAfterHalfAMetre) {
  const cv::Mat texture = Texture();
  FrontendConfig config;
  config.keyframe.max_translation_m = 0.52;  // frame 10 is at 0.50 m: not on the boundary
  Odometry odometry(PlaneCamera(), config);
  std::optional<TrackResult> keyframe_result;
  std::size_t k = 0;
  for (; k < 20 && !keyframe_result; ++k) {
    const TrackResult r = odometry.Track(PlaneFrame(texture, k));
    if (k > 0 && r.status == TrackStatus::kNewKeyframe) keyframe_result = r;
  }
  ASSERT_TRUE(keyframe_result.has_value());
  EXPECT_EQ(k - 1, 11u);  // 11 * 0.05 m = 0.55 m > 0.52 m
  const TrackResult& r = *keyframe_result;
  ASSERT_TRUE(r.keyframe && r.edge);
  EXPECT_EQ(r.keyframe->id, 1);
  EXPECT_EQ(r.keyframe->frame_index, 11u);
  EXPECT_EQ(r.keyframe->features.size(), r.keyframe->features.points_c.size());
  EXPECT_EQ(r.edge->prev_id, 0);
  EXPECT_EQ(r.edge->cur_id, 1);
  EXPECT_NEAR(r.edge->T_prev_cur.translation().x(), TrueX(11), 3e-3);
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(r.edge->information);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(Odometry, KeyframesTrackedAgainstOneReferenceChainTheirEdges) {
  // Keyframes every 0.1 m (2 frames), the reference kept for 0.3 m: keyframes 1 and 2 are
  // tracked against keyframe 0, keyframe 3 (0.3 m) against it too and then made the reference.
  // Each edge is the pose of its keyframe in the previous one, so the edges chain to the
  // keyframes' poses.
  const cv::Mat texture = Texture();
  FrontendConfig config;
  config.keyframe.max_translation_m = 0.09;
  config.keyframe.reference_max_translation_m = 0.29;
  config.keyframe.reference_min_inliers = 0;
  Odometry odometry(PlaneCamera(), config);
  std::vector<TrackResult> keyframes;
  for (std::size_t k = 0; k < 13; ++k) {
    TrackResult r = odometry.Track(PlaneFrame(texture, k));
    ASSERT_TRUE(r.T_w_c.has_value()) << k << ": " << r.reason;
    if (r.keyframe) keyframes.push_back(std::move(r));
  }
  ASSERT_EQ(keyframes.size(), 7u);  // frames 0, 2, 4, ..., 12
  for (std::size_t i = 1; i < keyframes.size(); ++i) {
    const TrackResult& r = keyframes[i];
    ASSERT_TRUE(r.edge.has_value()) << i;
    EXPECT_EQ(r.edge->prev_id, keyframes[i - 1].keyframe->id);
    EXPECT_EQ(r.edge->cur_id, r.keyframe->id);
    EXPECT_EQ(r.keyframe->frame_index, 2 * i);
    const Pose chained = keyframes[i - 1].keyframe->T_w_c.Inverse() * r.keyframe->T_w_c;
    EXPECT_LT((chained.translation() - r.edge->T_prev_cur.translation()).norm(), 1e-9) << i;
    EXPECT_NEAR(r.edge->T_prev_cur.translation().x(), TrueX(2), 3e-3) << i;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(r.edge->information);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << i;
  }
  // An edge is as uncertain as its keyframe's pose in the reference: keyframe 2, farther from
  // it, has less information than keyframe 1.
  const double first = keyframes[1].edge->information(0, 0);
  const double second = keyframes[2].edge->information(0, 0);
  EXPECT_LT(second, first);
  // Keyframe 3 became the reference (the reference's 0.29 m fired), so keyframe 4's edge is
  // again 0.1 m from its reference, as certain as keyframe 1's.
  EXPECT_NE(keyframes[3].reason.find("> 0.29 m"), std::string::npos) << keyframes[3].reason;
  EXPECT_NE(keyframes[2].reason.find("> 0.09 m"), std::string::npos) << keyframes[2].reason;
  EXPECT_NEAR(keyframes[4].edge->information(0, 0) / first, 1.0, 0.2);
  // The measured edges come from the reference each keyframe was tracked against: keyframes 1
  // to 3 from keyframe 0, 4 to 6 from keyframe 3; they are the keyframes' poses in it, with the
  // tracking's information (the chained edge of keyframe 1 is the same measurement).
  for (std::size_t i = 1; i < keyframes.size(); ++i) {
    const TrackResult& r = keyframes[i];
    ASSERT_TRUE(r.measured.has_value()) << i;
    const std::size_t reference = i <= 3 ? 0 : 3;
    EXPECT_EQ(r.measured->prev_id, keyframes[reference].keyframe->id) << i;
    EXPECT_EQ(r.measured->cur_id, r.keyframe->id) << i;
    const Pose in_reference = keyframes[reference].keyframe->T_w_c.Inverse() * r.keyframe->T_w_c;
    EXPECT_LT((in_reference.translation() - r.measured->T_prev_cur.translation()).norm(), 1e-9);
    EXPECT_NEAR(r.measured->T_prev_cur.translation().x(), TrueX(2 * (i - reference)), 3e-3) << i;
  }
  EXPECT_EQ(keyframes[1].measured->information, keyframes[1].edge->information);
}

TEST(Odometry, AReferenceThatNoLongerTracksGivesWayToTheNewestKeyframe) {
  // The reference is never replaced by the policy (unlimited reach, no inlier rule), so its
  // overlap with the frames shrinks by 4 px a frame until a frame cannot be tracked against it;
  // that frame is tracked against the newest keyframe instead, which becomes the reference.
  const cv::Mat texture = Texture();
  FrontendConfig config;
  config.keyframe.reference_max_translation_m = 1e6;
  config.keyframe.min_tracked_fraction = 0.0;
  config.keyframe.reference_min_inliers = 0;
  Odometry odometry(PlaneCamera(), config);
  int keyframes = 0;
  for (std::size_t k = 0; k < 170; ++k) {
    const TrackResult r = odometry.Track(PlaneFrame(texture, k));
    ASSERT_TRUE(r.T_w_c.has_value()) << k << ": " << r.reason;
    EXPECT_EQ(r.segment, 0) << k;
    EXPECT_NEAR(r.T_w_c->translation().x(), TrueX(k), 0.01) << k;
    keyframes += r.keyframe ? 1 : 0;
  }
  EXPECT_GT(keyframes, 15);  // every 0.5 m (10 frames)
}

TEST(Odometry, ReportsALossOnABlackFrameAndRestartsInANewSegment) {
  const cv::Mat texture = Texture();
  Odometry odometry(PlaneCamera());
  EXPECT_EQ(odometry.Track(PlaneFrame(texture, 0)).status, TrackStatus::kNewKeyframe);
  const TrackResult lost = odometry.Track(BlackFrame(1));
  EXPECT_EQ(lost.status, TrackStatus::kLost);
  EXPECT_FALSE(lost.T_w_c.has_value());
  EXPECT_FALSE(lost.keyframe.has_value());
  EXPECT_FALSE(lost.reason.empty());

  const TrackResult still_lost = odometry.Track(BlackFrame(2));
  EXPECT_EQ(still_lost.status, TrackStatus::kLost);
  EXPECT_NE(still_lost.reason.find("waiting"), std::string::npos) << still_lost.reason;

  const TrackResult restarted = odometry.Track(PlaneFrame(texture, 3));
  EXPECT_EQ(restarted.status, TrackStatus::kReinitialised) << restarted.reason;
  EXPECT_EQ(restarted.segment, 1);
  ASSERT_TRUE(restarted.keyframe.has_value());
  EXPECT_EQ(restarted.keyframe->segment, 1);
  EXPECT_FALSE(restarted.edge.has_value());

  const TrackResult next = odometry.Track(PlaneFrame(texture, 4));
  EXPECT_EQ(next.status, TrackStatus::kOk) << next.reason;
  EXPECT_EQ(next.segment, 1);
  ASSERT_TRUE(next.T_w_c.has_value());
  // The new segment is anchored at the last tracked pose (frame 0): it sees one frame of motion.
  EXPECT_NEAR(next.T_w_c->translation().x(), TrueX(1), 2e-3);
}

TEST(Odometry, WaitsForAGoodFirstFrame) {
  const cv::Mat texture = Texture();
  Odometry odometry(PlaneCamera());
  const TrackResult black = odometry.Track(BlackFrame(0));
  EXPECT_EQ(black.status, TrackStatus::kLost);
  EXPECT_EQ(black.segment, -1);
  const TrackResult first = odometry.Track(PlaneFrame(texture, 1));
  EXPECT_EQ(first.status, TrackStatus::kNewKeyframe);
  EXPECT_EQ(first.segment, 0);
  EXPECT_EQ(first.keyframe->id, 0);
}

TEST(Odometry, SurvivesEmptyAndBlurredFramesWithoutInventingPoses) {
  const cv::Mat texture = Texture();
  Odometry odometry(PlaneCamera());
  odometry.Track(PlaneFrame(texture, 0));
  StereoFrame empty = PlaneFrame(texture, 1);
  empty.right = cv::Mat();
  const TrackResult r_empty = odometry.Track(empty);
  EXPECT_EQ(r_empty.status, TrackStatus::kLost);
  EXPECT_FALSE(r_empty.T_w_c.has_value());

  odometry.Track(PlaneFrame(texture, 2));  // restarts
  StereoFrame blurred = PlaneFrame(texture, 3);
  cv::GaussianBlur(blurred.left, blurred.left, cv::Size(0, 0), 12.0);
  cv::GaussianBlur(blurred.right, blurred.right, cv::Size(0, 0), 12.0);
  const TrackResult r_blur = odometry.Track(blurred);
  if (r_blur.T_w_c) {  // tracked anyway: then the pose must be right (segment 1 starts at 0)
    EXPECT_NEAR(r_blur.T_w_c->translation().x(), TrueX(1), 5e-3) << r_blur.reason;
  } else {
    EXPECT_EQ(r_blur.status, TrackStatus::kLost);
  }
}

}  // namespace
}  // namespace furrow::frontend

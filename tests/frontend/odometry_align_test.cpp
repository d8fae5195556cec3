// Sub-pixel patch alignment used by the tracker (frontend/src/tracking_align.hpp): known
// shifts, zooms and brightness changes of a smooth synthetic texture are recovered.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "../../frontend/src/tracking_align.hpp"

namespace furrow::frontend::internal {
namespace {

/// A smooth random texture defined everywhere (sum of plane waves, wavelengths 9-25 px), so a
/// warped image is rendered exactly instead of resampled (cv::warpAffine quantises sub-pixel
/// positions to 1/32 px, which would bias the truth itself).
struct Waves {
  std::vector<Eigen::Vector3d> waves;  // (kx, ky, phase)
  Waves() {
    cv::RNG rng(7);
    for (int i = 0; i < 24; ++i) {
      const double angle = rng.uniform(0.0, CV_PI), wavelength = rng.uniform(9.0, 25.0);
      const double k = 2.0 * CV_PI / wavelength;
      waves.emplace_back(k * std::cos(angle), k * std::sin(angle), rng.uniform(0.0, 2.0 * CV_PI));
    }
  }
  double operator()(const Eigen::Vector2d& p) const {
    double v = 0.0;
    for (const Eigen::Vector3d& w : waves)
      v += std::sin(w.x() * p.x() + w.y() * p.y() + w.z());
    return 128.0 + 90.0 * v / std::sqrt(static_cast<double>(waves.size()) * 2.0);
  }
};

/// The image whose pixel q shows the texture at A^-1 (q - c - t) + c: content moved by t and
/// scaled by A about c.
cv::Mat Warped(const Eigen::Matrix2d& A, const Eigen::Vector2d& t, const Eigen::Vector2d& c) {
  static const Waves texture;
  const Eigen::Matrix2d A_inv = A.inverse();
  cv::Mat out(360, 480, CV_8U);
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      const double v = texture(A_inv * (Eigen::Vector2d(x, y) - c - t) + c);
      out.at<uchar>(y, x) = cv::saturate_cast<uchar>(v);
    }
  }
  return out;
}

cv::Mat Texture() {
  return Warped(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), {0, 0});
}

const Eigen::Vector2d kPoint(240.0, 180.0);

TEST(AlignPatch, RecoversASubPixelShift) {
  const cv::Mat ref = Texture();
  const Eigen::Vector2d t(1.3, -0.7);
  const cv::Mat cur = Warped(Eigen::Matrix2d::Identity(), t, kPoint);
  AlignOptions options;
  const auto uv = AlignPatch(ref, kPoint, cur, kPoint + t + Eigen::Vector2d(0.8, 0.6), options);
  ASSERT_TRUE(uv.has_value());
  EXPECT_LT((*uv - (kPoint + t)).norm(), 0.02);
}

TEST(AlignPatch, HorizontalModelMovesAlongTheRowOnly) {
  const cv::Mat ref = Texture();
  const Eigen::Vector2d t(-2.4, 0.0);
  const cv::Mat cur = Warped(Eigen::Matrix2d::Identity(), t, kPoint);
  AlignOptions options;
  options.model = WarpModel::kHorizontal;
  const auto uv = AlignPatch(ref, kPoint, cur, kPoint + Eigen::Vector2d(-1.5, 0.0), options);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), kPoint.x() + t.x(), 0.02);
  EXPECT_EQ(uv->y(), kPoint.y());
}

TEST(AlignPatch, AffineAndHomographyFollowAZoom) {
  const cv::Mat ref = Texture();
  const Eigen::Matrix2d A = 1.15 * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d t(0.6, 0.9);
  const cv::Mat cur = Warped(A, t, kPoint);
  for (const WarpModel model : {WarpModel::kAffine, WarpModel::kHomography}) {
    AlignOptions options;
    options.half_window = 6;
    options.model = model;
    options.initial_scale = 1.1;  // a prediction, not the truth
    const auto uv = AlignPatch(ref, kPoint, cur, kPoint + t + Eigen::Vector2d(0.5, -0.5), options);
    ASSERT_TRUE(uv.has_value()) << static_cast<int>(model);
    EXPECT_LT((*uv - (kPoint + t)).norm(), 0.03) << static_cast<int>(model);
  }
}

// The tracker stops once an update moves the centre by under 0.01 px and caps the homography at
// 5 iterations (tracking_measure.cpp): the result stays within 0.01 px of a full run.
TEST(AlignPatch, EarlyStopAndIterationCapStayCloseToTheFullRun) {
  const cv::Mat ref = Texture();
  const Eigen::Vector2d t(-0.7, 0.4);
  const cv::Mat cur = Warped(1.08 * Eigen::Matrix2d::Identity(), t, kPoint);
  const cv::Mat right = Warped(Eigen::Matrix2d::Identity(), Eigen::Vector2d(-3.3, 0.0), kPoint);
  for (const WarpModel model : {WarpModel::kHomography, WarpModel::kHorizontal}) {
    const bool stereo = model == WarpModel::kHorizontal;
    const Eigen::Vector2d truth = kPoint + (stereo ? Eigen::Vector2d(-3.3, 0.0) : t);
    const Eigen::Vector2d start =
        truth + (stereo ? Eigen::Vector2d(1.3, 0.0) : Eigen::Vector2d(0.6, 0.5));
    AlignOptions options;
    options.half_window = 6;
    options.model = model;
    options.remove_ramp = true;
    options.initial_scale = stereo ? 1.0 : 1.05;
    options.iterations = 30;
    const auto full = AlignPatch(ref, kPoint, stereo ? right : cur, start, options);
    options.min_update_px = 0.01;
    options.iterations = stereo ? 10 : 5;
    const auto fast = AlignPatch(ref, kPoint, stereo ? right : cur, start, options);
    ASSERT_TRUE(full.has_value() && fast.has_value()) << static_cast<int>(model);
    EXPECT_LT((*fast - *full).norm(), 0.01) << static_cast<int>(model);
    EXPECT_LT((*fast - truth).norm(), 0.05) << static_cast<int>(model);
  }
}

TEST(AlignPatch, IgnoresGainOffsetAndAnIlluminationRamp) {
  const cv::Mat ref = Texture();
  const Eigen::Vector2d t(0.4, 0.3);
  cv::Mat cur;
  Warped(Eigen::Matrix2d::Identity(), t, kPoint).convertTo(cur, CV_32F, 0.8, 15.0);
  for (int y = 0; y < cur.rows; ++y) {
    for (int x = 0; x < cur.cols; ++x)
      cur.at<float>(y, x) += 0.15f * static_cast<float>(y);
  }
  cur.convertTo(cur, CV_8U);
  AlignOptions options;
  options.remove_ramp = true;
  const auto uv = AlignPatch(ref, kPoint, cur, kPoint, options);
  ASSERT_TRUE(uv.has_value());
  EXPECT_LT((*uv - (kPoint + t)).norm(), 0.03);
}

TEST(AlignPatch, RefusesFlatPatchesBorderPatchesAndFarStarts) {
  const cv::Mat ref = Texture();
  const cv::Mat flat(360, 480, CV_8U, cv::Scalar(128));
  AlignOptions options;
  EXPECT_FALSE(AlignPatch(flat, kPoint, ref, kPoint, options).has_value());
  EXPECT_FALSE(AlignPatch(ref, Eigen::Vector2d(2.0, 180.0), ref, kPoint, options).has_value());
  EXPECT_FALSE(AlignPatch(ref, kPoint, ref, Eigen::Vector2d(478.0, 180.0), options).has_value());
  options.max_shift = 0.5;  // the true position is 3 px from the start
  EXPECT_FALSE(AlignPatch(ref, kPoint, ref, kPoint + Eigen::Vector2d(3.0, 0.0), options));
}

}  // namespace
}  // namespace furrow::frontend::internal

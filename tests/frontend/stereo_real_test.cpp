// Stereo matching on real rectified pairs against reference disparities: prints the
// fraction of matches within 1 px of the reference; the target is above 95 %.
//   - Middlebury Aloe (full size, via OpenCV's sample data): aloeGT.png holds the disparity in
//     pixels times 1, 0 = unknown (OpenCV's ximgproc::readGT reads these 8-bit Middlebury maps
//     as value * 16 = disparity * 16); the values span 40..211 px, as the pair's disparities do.
//     This is measured ground truth: the 95 % target is asserted.
//   - KITTI 00 pair from slambook2: disparity.png is a dense 8-bit map of integer disparities in
//     pixels (slambook2 reads it as disparity = value), 1..120 px. It is not ground truth but a
//     smoothed dense estimate (blobs over trees, values in the sky), rounded to whole pixels:
//     OpenCV's SGBM agrees with it within 1 px at 96 % of our matched points, our sparse matches
//     agree with SGBM's sub-pixel values at 92 % and with the reference at about 83 %. The test
//     asserts a regression floor of 80 % and prints the figure; the 95 % target is not met here.
// The camera only converts disparity to depth: any fx and baseline work, with the depth range
// chosen so that the disparity range covers the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "furrow/frontend/features.hpp"

namespace furrow::frontend {
namespace {

struct RealPair {
  std::filesystem::path left, right, reference;
  double fx = 0.0, baseline_m = 0.0;
  double min_disparity_px = 0.0, max_disparity_px = 0.0;
};

StereoCamera CameraFor(const RealPair& pair, cv::Size size) {
  StereoCamera c;
  c.fx = c.fy = pair.fx;
  c.cx = size.width / 2.0;
  c.cy = size.height / 2.0;
  c.baseline_m = pair.baseline_m;
  c.width = size.width;
  c.height = size.height;
  return c;
}

struct RealPairScore {
  std::size_t matches = 0, with_reference = 0, within_1px = 0;
  double median_error = 0.0;
};

RealPairScore Evaluate(const RealPair& pair) {
  const cv::Mat left = cv::imread(pair.left.string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat right = cv::imread(pair.right.string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat reference = cv::imread(pair.reference.string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(reference.type(), CV_8UC1);
  EXPECT_EQ(reference.size(), left.size());
  const StereoCamera camera = CameraFor(pair, left.size());
  StereoMatchConfig config;
  config.min_depth_m = camera.Bf() / pair.max_disparity_px;
  config.max_depth_m = camera.Bf() / pair.min_disparity_px;
  const StereoFeatureSets f = ExtractOrbStereo(left, right, OrbConfig{});
  const StereoFeatures m = MatchStereo(f.left, f.right, left, right, camera, config);
  RealPairScore s;
  s.matches = m.size();
  std::vector<double> errors;
  for (std::size_t k = 0; k < m.size(); ++k) {
    const int value = reference.at<std::uint8_t>(cvRound(m.left[k].pt.y), cvRound(m.left[k].pt.x));
    if (value == 0) continue;  // unknown
    errors.push_back(std::abs(m.disparity[k] - value));
  }
  s.with_reference = errors.size();
  s.within_1px = static_cast<std::size_t>(
      std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 1.0; }));
  if (!errors.empty()) {
    std::nth_element(errors.begin(),
                     errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2), errors.end());
    s.median_error = errors[errors.size() / 2];
  }
  std::printf(
      "%s: %zu of %zu/%zu features matched, %zu with a reference disparity, %.2f %% within "
      "1 px, median |error| %.2f px\n",
      pair.left.parent_path().filename().c_str(), s.matches, f.left.keypoints.size(),
      f.right.keypoints.size(), s.with_reference,
      100.0 * static_cast<double>(s.within_1px) / static_cast<double>(s.with_reference),
      s.median_error);
  return s;
}

void ExpectAccurate(const RealPair& pair, double min_fraction) {
  for (const auto& file : {pair.left, pair.right, pair.reference}) {
    if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " absent (real-data test)";
  }
  const RealPairScore s = Evaluate(pair);
  ASSERT_GT(s.with_reference, 400u);
  EXPECT_GT(static_cast<double>(s.within_1px),
            min_fraction * static_cast<double>(s.with_reference));
  EXPECT_LT(s.median_error, 0.5);
}

TEST(StereoReal, MiddleburyAloe) {
  const std::filesystem::path dir = "../shared/data/stereo/middlebury_aloe";
  ExpectAccurate(
      {dir / "aloeL.jpg", dir / "aloeR.jpg", dir / "aloeGT.png", 1000.0, 0.1, 1.0, 300.0}, 0.95);
}

TEST(StereoReal, KittiPair) {
  const std::filesystem::path dir = "../shared/data/stereo/kitti_pair";
  // KITTI 00 camera (data README): f = 718.856 px, b = 0.573 m.
  ExpectAccurate(
      {dir / "left.png", dir / "right.png", dir / "disparity.png", 718.856, 0.573, 1.0, 150.0},
      0.80);
}

}  // namespace
}  // namespace furrow::frontend

// The EuRoC reader on real data (../shared/data/stereo/euroc_micro_V101): pairing, and a check
// that rectification puts matching ORB features on the same row, which raw images do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "furrow/datasets/dataset.hpp"

namespace furrow::datasets {
namespace {

const std::string kFolder = "../shared/data/stereo/euroc_micro_V101";

/// Median |y_left - y_right| of cross-checked ORB matches with a plausible disparity.
double MedianRowError(const cv::Mat& left, const cv::Mat& right, std::size_t* matches) {
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(2000);
  std::vector<cv::KeyPoint> kl, kr;
  cv::Mat dl, dr;
  orb->detectAndCompute(left, cv::noArray(), kl, dl);
  orb->detectAndCompute(right, cv::noArray(), kr, dr);
  std::vector<cv::DMatch> raw;
  cv::BFMatcher(cv::NORM_HAMMING, /*crossCheck=*/true).match(dl, dr, raw);
  std::vector<double> dy;
  for (const cv::DMatch& m : raw) {
    const cv::Point2f& pl = kl[static_cast<std::size_t>(m.queryIdx)].pt;
    const cv::Point2f& pr = kr[static_cast<std::size_t>(m.trainIdx)].pt;
    const double dx = static_cast<double>(pl.x - pr.x);
    if (m.distance < 50.0f && dx > -10.0 && dx < 150.0) {
      dy.push_back(std::abs(static_cast<double>(pl.y - pr.y)));
    }
  }
  *matches = dy.size();
  if (dy.empty()) return 1e9;
  std::nth_element(dy.begin(), dy.begin() + static_cast<std::ptrdiff_t>(dy.size() / 2), dy.end());
  return dy[dy.size() / 2];
}

/// The unrectified images of pair i (every cam0 image has a cam1 image of the same name here).
std::pair<cv::Mat, cv::Mat> RawPair(std::size_t i) {
  std::vector<std::filesystem::path> names;
  for (const auto& e : std::filesystem::directory_iterator(kFolder + "/mav0/cam0/data")) {
    names.push_back(e.path().filename());
  }
  std::sort(names.begin(), names.end());
  const std::string name = names.at(i).string();
  return {cv::imread(kFolder + "/mav0/cam0/data/" + name, cv::IMREAD_GRAYSCALE),
          cv::imread(kFolder + "/mav0/cam1/data/" + name, cv::IMREAD_GRAYSCALE)};
}

TEST(EurocReal, PairsRectifiesAndExpressesGroundTruthForTheRectifiedCamera) {
  if (!std::filesystem::exists(kFolder)) {
    GTEST_SKIP() << kFolder << " is absent; the real-data EuRoC check did not run";
  }
  DatasetOptions options;
  options.ground_truth = kFolder + "/V101_leftcam_groundtruth.txt";
  options.ground_truth_frame = GroundTruthFrame::kCamera;  // the file is the left camera
  const auto dataset = OpenDataset(kFolder, options);
  ASSERT_EQ(dataset->Kind(), "euroc");
  ASSERT_EQ(dataset->Size(), 95u);
  EXPECT_GT(dataset->Camera().baseline_m, 0.10);
  EXPECT_LT(dataset->Camera().baseline_m, 0.12);
  for (const std::string& w : dataset->Warnings())
    std::cout << "warning: " << w << "\n";

  ASSERT_TRUE(dataset->GroundTruth().has_value());
  EXPECT_GT(dataset->GroundTruth()->size(), 0u);
  for (const StampedPose& sp : *dataset->GroundTruth())
    EXPECT_TRUE(sp.pose.IsFinite());

  const std::size_t i = 40;
  const StereoFrame frame = dataset->Frame(i);
  std::size_t n_rect = 0, n_raw = 0;
  const double rect = MedianRowError(frame.left, frame.right, &n_rect);
  const auto [raw_left, raw_right] = RawPair(i);
  const double raw = MedianRowError(raw_left, raw_right, &n_raw);
  std::cout << "EuRoC V101 frame " << i << ": median |y_left - y_right| rectified " << rect
            << " px (" << n_rect << " matches), raw " << raw << " px (" << n_raw << " matches)\n";
  EXPECT_GT(n_rect, 50u);
  EXPECT_LT(rect, 0.5);
  EXPECT_GT(raw, rect);
}

}  // namespace
}  // namespace furrow::datasets

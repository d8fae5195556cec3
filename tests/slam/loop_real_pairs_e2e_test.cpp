// The loop's geometric check (4-way stereo matching, depth band, RANSAC PnP, stereo refinement)
// on real image pairs with ground truth, from ../shared/data; skipped when it is absent.
// - KITTI raw 2011_09_26, rectified by furrow: pairs one and two frames apart (0.4-0.9 m and
//   0.8-1.9 m), T_m_q against the GPS/INS ground truth of the rectified left camera.
// - EuRoC V1_01 micro: pairs up to 9 s apart while the vehicle moves less than 1 cm.
// Pairs are taken with the default config, through slam::FrameFeatures as `furrow loops verify`
// does. Issue 18's targets for a loop pose: distance error | ||t^|| - ||t|| | at most 10 mm and
// vector error ||t^ - t|| at most 40 mm; here on the medians (the ground truth's own relative
// error over 0.1-0.3 s is not known to better than a centimetre: 1 ms of its timing is 7 mm).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "furrow/datasets/dataset.hpp"
#include "furrow/eval/loop_metrics.hpp"
#include "furrow/loop/geometry.hpp"
#include "furrow/slam/loop_keyframes.hpp"

namespace furrow::slam {
namespace {

const std::string kKittiRaw = "../shared/data/stereo/kitti_raw_2011_09_26";
const std::string kEuroc = "../shared/data/stereo/euroc_micro_V101";

struct PairFigures {
  int tried = 0, verified = 0;
  std::vector<double> distance_error_m, translation_error_m, rotation_error_deg;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Verifies (query, match) frame pairs of `dataset` with the default config, against its
/// ground truth; prints one line of figures under `name`.
PairFigures VerifyPairs(const datasets::Dataset& dataset,
                        const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                        const std::string& name) {
  const frontend::FrontendConfig fe;
  const loop::LoopConfig lc = EffectiveLoopConfig({}, fe, 10.0);
  const std::vector<std::optional<Pose>> gt = datasets::GroundTruthPerFrame(dataset);
  PairFigures f;
  for (const auto& [q, m] : pairs) {
    if (!gt[q] || !gt[m]) continue;
    ++f.tried;
    const frontend::StereoFeatures fq = FrameFeatures(dataset.Frame(q), dataset.Camera(), fe);
    const frontend::StereoFeatures fm = FrameFeatures(dataset.Frame(m), dataset.Camera(), fe);
    const loop::GeometryResult r =
        loop::VerifyPair(loop::MakeEntryFeatures(fq), loop::MakeEntryFeatures(fm), dataset.Camera(),
                         lc.geometry, lc.mode, lc.geometry.seed);
    if (!r.ok) continue;
    ++f.verified;
    const eval::DetectionCheck c = eval::CheckDetection(*gt[q], *gt[m], true, r.T_m_q, {});
    f.distance_error_m.push_back(c.distance_error_m);
    f.translation_error_m.push_back(c.translation_error_m);
    f.rotation_error_deg.push_back(c.rotation_error_deg);
  }
  std::cout << "[ real pairs ] " << name << ": " << f.verified << " of " << f.tried
            << " verified; median distance error " << 1000.0 * Median(f.distance_error_m)
            << " mm, vector error " << 1000.0 * Median(f.translation_error_m)
            << " mm, rotation error " << Median(f.rotation_error_deg) << " deg\n";
  return f;
}

TEST(LoopRealPairs, KittiRawPairsGiveTheLoopPoseWithinTheTargets) {
  if (!std::filesystem::exists(kKittiRaw)) {
    GTEST_SKIP() << kKittiRaw << " is absent; the real-pair loop check did not run";
  }
  datasets::DatasetOptions options;
  options.ground_truth = kKittiRaw + "/groundtruth_cam0_rect.tum";
  const std::unique_ptr<datasets::Dataset> dataset = datasets::OpenDataset(kKittiRaw, options);
  std::vector<std::pair<std::size_t, std::size_t>> one, two;
  for (std::size_t q = 5; q < dataset->Size(); q += 10) {
    one.emplace_back(q, q - 1);
    two.emplace_back(q, q - 2);
  }
  const PairFigures near = VerifyPairs(*dataset, one, "KITTI raw, one frame apart");
  EXPECT_EQ(near.verified, near.tried);
  EXPECT_GE(near.tried, 20);
  EXPECT_LT(Median(near.distance_error_m), 0.010);
  EXPECT_LT(Median(near.translation_error_m), 0.040);
  EXPECT_LT(Median(near.rotation_error_deg), 0.2);
  const PairFigures far = VerifyPairs(*dataset, two, "KITTI raw, two frames apart");
  EXPECT_GE(far.verified, far.tried * 8 / 10);
  EXPECT_LT(Median(far.translation_error_m), 0.060);
}

TEST(LoopRealPairs, EurocPairsOfAStillVehicleGiveNoMotion) {
  if (!std::filesystem::exists(kEuroc)) {
    GTEST_SKIP() << kEuroc << " is absent; the real-pair loop check did not run";
  }
  datasets::DatasetOptions options;
  options.ground_truth = kEuroc + "/V101_leftcam_groundtruth.txt";
  options.ground_truth_frame = datasets::GroundTruthFrame::kCamera;
  const std::unique_ptr<datasets::Dataset> dataset = datasets::OpenDataset(kEuroc, options);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t q = 30; q < dataset->Size(); q += 5)
    pairs.emplace_back(q, q - 30);
  const PairFigures f = VerifyPairs(*dataset, pairs, "EuRoC V1_01 micro, 30 frames apart");
  EXPECT_EQ(f.verified, f.tried);
  EXPECT_GE(f.tried, 8);
  EXPECT_LT(Median(f.distance_error_m), 0.010);
  EXPECT_LT(Median(f.translation_error_m), 0.010);
  // 0.22 deg measured: more than on KITTI (0.05). Not explained yet (the rectification monitor
  // finds 0.04 px of residual here; the Vicon-to-camera ground truth's own orientation error
  // is not given); the limit keeps a margin above what is measured.
  EXPECT_LT(Median(f.rotation_error_deg), 0.4);
}

}  // namespace
}  // namespace furrow::slam

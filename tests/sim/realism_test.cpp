// What later stages rely on: ORB finds enough, well spread keypoints in the default field, and
// the field is perceptually aliased (mid-field places look alike, headlands differ).
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "furrow/sim/simulator.hpp"
#include "sim_fixture.hpp"

namespace furrow::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Largest share of the keypoints that falls in one cell of a `cell` x `cell` pixel grid.
double LargestCellShare(const std::vector<cv::KeyPoint>& kps, cv::Size size, int cell) {
  const int nx = (size.width + cell - 1) / cell, ny = (size.height + cell - 1) / cell;
  std::vector<int> count(static_cast<std::size_t>(nx * ny), 0);
  for (const cv::KeyPoint& k : kps) {
    const int x = std::min(nx - 1, static_cast<int>(k.pt.x) / cell);
    const int y = std::min(ny - 1, static_cast<int>(k.pt.y) / cell);
    ++count[static_cast<std::size_t>(y * nx + x)];
  }
  int most = 0;
  for (int c : count)
    most = std::max(most, c);
  return static_cast<double>(most) / static_cast<double>(std::max<std::size_t>(1, kps.size()));
}

struct OrbFigures {
  std::size_t fewest = 1u << 30;
  double worst_share = 0;
};

/// ORB (2000 features) on both images of every `step`-th frame.
OrbFigures Orb(const Simulator& sim, std::size_t step) {
  const cv::Ptr<cv::ORB> orb = cv::ORB::create(2000);
  OrbFigures out;
  for (std::size_t i = 0; i < sim.size(); i += step) {
    const SimFrame f = sim.Render(i);
    for (const cv::Mat* image : {&f.stereo.left, &f.stereo.right}) {
      std::vector<cv::KeyPoint> kps;
      orb->detect(*image, kps);
      out.fewest = std::min(out.fewest, kps.size());
      out.worst_share = std::max(out.worst_share, LargestCellShare(kps, image->size(), 35));
    }
  }
  return out;
}

TEST(Realism, OrbFindsAThousandWellSpreadKeypointsPerImage) {
  const OrbFigures full = Orb(testing::Shared(Scenario::kField, 1.0), 300);
  std::cout << "[ sim ] ORB(2000), field at 1024x544: fewest keypoints " << full.fewest
            << ", largest 35x35 cell share " << 100 * full.worst_share << " %\n";
  EXPECT_GE(full.fewest, 1000u);
  EXPECT_LE(full.worst_share, 0.05);
}

TEST(Realism, OrbFindsAThousandKeypointsAtHalfScaleToo) {
  const OrbFigures half = Orb(testing::Shared(), 150);
  std::cout << "[ sim ] ORB(2000), field at 512x272: fewest keypoints " << half.fewest
            << ", largest 35x35 cell share " << 100 * half.worst_share << " %\n";
  EXPECT_GE(half.fewest, 1000u);
  EXPECT_LE(half.worst_share, 0.08);
}

/// Global descriptor: the image downsampled to 32x17, zero mean, unit norm.
cv::Mat Thumbnail(const cv::Mat& gray) {
  cv::Mat small, f;
  cv::resize(gray, small, cv::Size(32, 17), 0, 0, cv::INTER_AREA);
  small.convertTo(f, CV_64F);
  f -= cv::mean(f)[0];
  return f / cv::norm(f);
}

double Similarity(const Simulator& sim, int a, int b) {
  return Thumbnail(sim.Render(static_cast<std::size_t>(a)).stereo.left)
      .dot(Thumbnail(sim.Render(static_cast<std::size_t>(b)).stereo.left));
}

/// The first frame from `from` on a pass heading north (or south) at row position y.
int OnPass(const Simulator& sim, bool north, double y, std::size_t from = 0) {
  const double want = north ? kPi / 2 : -kPi / 2;
  for (std::size_t i = from; i < sim.size(); ++i) {
    const Pose& T = sim.GroundTruth()[i].pose;
    if (std::abs(T.translation().y() - y) < 0.3 && std::abs(testing::Heading(T) - want) < 0.15) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

/// Mid-field pairs 10 m apart on one pass, headland pairs (north vs south turns).
void AliasingFigures(const Simulator& sim, double* mid_min, double* headland_max) {
  const double L = testing::Param(sim, "world.field_length_m");
  *mid_min = 1.0, *headland_max = -1.0;
  for (bool north : {true, false}) {
    const int a = OnPass(sim, north, north ? L / 2 - 5 : L / 2 + 5);
    ASSERT_GE(a, 0);
    const int b = OnPass(sim, north, north ? L / 2 + 5 : L / 2 - 5, static_cast<std::size_t>(a));
    ASSERT_GT(b, a);
    *mid_min = std::min(*mid_min, Similarity(sim, a, b));
  }
  const int n = testing::FindFrame(sim, [&](double, double y) { return y > L + 3.0; });
  const int s = testing::FindFrame(sim, [&](double, double y) { return y < -3.0; });
  const int n2 = testing::FindFrame(
      sim, [&](double, double y) { return y > L + 3.0; }, static_cast<std::size_t>(s));
  ASSERT_GE(n, 0);
  ASSERT_GE(s, 0);
  ASSERT_GE(n2, 0);
  *headland_max = std::max(Similarity(sim, n, s), Similarity(sim, s, n2));
}

TEST(Realism, MidFieldPlacesLookMoreAlikeThanDifferentHeadlands) {
  double mid, headland;
  AliasingFigures(testing::Shared(), &mid, &headland);
  std::cout << "[ sim ] thumbnail correlation: frames 10 m apart mid-field >= " << mid
            << ", frames at different headlands <= " << headland << "\n";
  EXPECT_GT(mid, headland);
  EXPECT_GT(mid, 0.8);
}

TEST(Realism, TheDistinctiveControlIsLessAliased) {
  SimConfig c;
  c.sensor = PresetModel(SensorPreset::kIdeal);
  c.scenario = Scenario::kDistinctive;
  c.scale = 0.5;
  c.duration_s = 30.0;
  const Simulator distinctive(c);
  const double L = testing::Param(distinctive, "world.field_length_m");
  const int a = OnPass(distinctive, true, L / 2 - 5), b = OnPass(distinctive, true, L / 2 + 5);
  const int fa = OnPass(testing::Shared(), true, L / 2 - 5);
  const int fb = OnPass(testing::Shared(), true, L / 2 + 5);
  const double d = Similarity(distinctive, a, b), f = Similarity(testing::Shared(), fa, fb);
  std::cout << "[ sim ] mid-field 10 m thumbnail correlation: field " << f << ", distinctive " << d
            << "\n";
  EXPECT_LT(d, f);
}

}  // namespace
}  // namespace furrow::sim

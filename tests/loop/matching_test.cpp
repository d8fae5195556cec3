// Ratio matching (DLD getMatches_neighratio), the 4-way intersection and the depth band.
#include <gtest/gtest.h>

#include "furrow/loop/matching.hpp"
#include "synthetic.hpp"

namespace furrow::loop {
namespace {

/// Descriptor whose first `bits` bits are set: Hamming(Bits(a), Bits(b)) = |a - b|.
vocab::Descriptor Bits(int bits) {
  vocab::Descriptor d{};
  for (int b = 0; b < bits; ++b)
    d[static_cast<std::size_t>(b / 64)] |= std::uint64_t{1} << (b % 64);
  return d;
}

TEST(RatioMatches, AcceptsOnlyClearNearestNeighbours) {
  // to: distances from from[0] = Bits(0) are 10 and 30 (ratio 0.33: accepted); from[1] = Bits(60)
  // sits between 50 (d 10) and 70 (d 10): ratio 1, rejected.
  const vocab::Descriptors to = {Bits(10), Bits(30), Bits(50), Bits(70)};
  const vocab::Descriptors from = {Bits(0), Bits(60)};
  const std::vector<Match> m = RatioMatches(from, to, 0.6);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].match_index, 0);
  EXPECT_EQ(m[0].query_index, 0);
  EXPECT_EQ(m[0].distance, 10);
}

TEST(RatioMatches, RatioBoundaryIsInclusive) {
  const vocab::Descriptors to = {Bits(6), Bits(10)};  // from Bits(0): 6 / 10 = 0.6
  EXPECT_EQ(RatioMatches({Bits(0)}, to, 0.6).size(), 1u);
  EXPECT_EQ(RatioMatches({Bits(0)}, to, 0.59).size(), 0u);
}

TEST(RatioMatches, AUniqueCandidatePassesAndTwoZeroDistancesFail) {
  EXPECT_EQ(RatioMatches({Bits(0)}, {Bits(100)}, 0.6).size(), 1u);
  EXPECT_EQ(RatioMatches({Bits(0)}, {Bits(0), Bits(0)}, 0.6).size(), 0u);
  EXPECT_TRUE(RatioMatches({Bits(0)}, {}, 0.6).empty());
}

TEST(RatioMatches, ASharedTargetKeepsTheNearerSource) {
  const vocab::Descriptors to = {Bits(100), Bits(250)};
  const vocab::Descriptors from = {Bits(110), Bits(103), Bits(108)};  // all nearest to to[0]
  const std::vector<Match> m = RatioMatches(from, to, 0.6);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].match_index, 1);
  EXPECT_EQ(m[0].distance, 3);
}

TEST(IntersectMatches, KeepsPairsOnWhichBothSidesAgree) {
  const std::vector<Match> left = {{0, 5, 1}, {1, 6, 1}, {2, 7, 1}};
  const std::vector<Match> right = {{0, 5, 2}, {1, 9, 2}, {3, 7, 2}};
  const std::vector<Match> both = IntersectMatches(left, right, 4);
  ASSERT_EQ(both.size(), 1u);
  EXPECT_EQ(both[0].match_index, 0);
  EXPECT_EQ(both[0].query_index, 5);
}

EntryFeatures AtDepths(const StereoCamera& camera, const std::vector<double>& depths) {
  EntryFeatures f;
  for (double z : depths) {
    const float d = static_cast<float>(camera.Bf() / z);
    f.keypoints.push_back({300.0f, 150.0f, 300.0f - d, 150.0f, 0});
  }
  f.left.resize(depths.size());
  f.right.resize(depths.size());
  return f;
}

TEST(TriangulateInBand, KeepsPositiveDepthsStrictlyInsideTheBand) {
  const StereoCamera camera = test::TestCamera();
  // Depths 0.3, 0.45, 10, 45, 55 m and a negative disparity (z = -20 m).
  const EntryFeatures f = AtDepths(camera, {0.3, 0.45, 10.0, 45.0, 55.0, -20.0});
  std::vector<Match> matches;
  for (int i = 0; i < 6; ++i)
    matches.push_back({i, i, 0});
  const GeometryConfig config;
  const std::vector<PointMatch> improved =
      TriangulateInBand(matches, f, camera, config, Mode::kImproved);
  ASSERT_EQ(improved.size(), 3u);
  EXPECT_EQ(improved[0].match_index, 1);
  EXPECT_EQ(improved[1].match_index, 2);
  EXPECT_EQ(improved[2].match_index, 3);
  EXPECT_NEAR(improved[1].p_m.z(), 10.0, 1e-3);
  EXPECT_NEAR(improved[1].p_m.x(), (300.0 - camera.cx) * 10.0 / camera.fx, 1e-3);
  EXPECT_GT(improved[1].cov_p_m(2, 2), improved[0].cov_p_m(2, 2));  // depth sigma grows with Z
  // SLD: near truncated to 0 m, |X| instead of Z, a point behind the camera passes.
  const std::vector<PointMatch> faithful =
      TriangulateInBand(matches, f, camera, config, Mode::kFaithful);
  std::vector<int> kept;
  for (const PointMatch& p : faithful)
    kept.push_back(p.match_index);
  EXPECT_EQ(kept, (std::vector<int>{0, 1, 2, 3, 5}));
}

TEST(MakeEntryFeatures, CopiesPixelsOctavesAndDescriptors) {
  std::mt19937_64 rng(1);
  const StereoCamera camera = test::TestCamera();
  const auto landmarks = test::MakeLandmarks(50, {-5, -2, 3}, {5, 2, 20}, 3, rng);
  const frontend::StereoFeatures f = test::Observe(landmarks, camera, Pose(), {}, rng);
  const EntryFeatures e = MakeEntryFeatures(f);
  ASSERT_EQ(e.size(), f.size());
  ASSERT_EQ(e.left.size(), f.size());
  EXPECT_FLOAT_EQ(e.keypoints[3].u_right, f.right[3].pt.x);
  EXPECT_EQ(e.keypoints[3].octave, f.left[3].octave);
  EXPECT_EQ(vocab::DescriptorsToMat(e.right).row(3).at<std::uint8_t>(5),
            f.right_descriptors.row(3).at<std::uint8_t>(5));
}

}  // namespace
}  // namespace furrow::loop

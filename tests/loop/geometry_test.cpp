// The geometric check on synthetic landmarks seen by two stereo cameras with a known T_m_q:
// exact recovery, consistency of the information under the assumed noise (NEES ~ 6), robustness
// to outliers, rejection of an unrelated candidate, the faithful and mono modes.
#include <gtest/gtest.h>

#include <random>

#include "furrow/frontend/keyframe.hpp"
#include "furrow/loop/geometry.hpp"
#include "synthetic.hpp"

namespace furrow::loop {
namespace {

using test::Deg;

struct PairFixture {
  StereoCamera camera = test::TestCamera();
  Pose T_w_m;  // match camera = world
  Pose T_m_q = Pose(ExpSO3(Eigen::Vector3d(0.02, 0.12, -0.03)), Eigen::Vector3d(0.6, -0.1, 1.5));
  std::vector<test::Landmark> landmarks;
  explicit PairFixture(std::mt19937_64& rng, int n = 400, double far = 30.0) {
    landmarks = test::MakeLandmarks(n, {-12.0, -3.0, 2.0}, {12.0, 2.0, far}, 3, rng);
  }
};

TEST(VerifyPair, RecoversTheRelativePoseWithoutNoise) {
  std::mt19937_64 rng(1);
  PairFixture fx(rng);
  const test::ObserveOptions exact;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, exact, rng));
  const EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, exact, rng));
  const GeometryResult g = VerifyPair(query, match, fx.camera, {}, Mode::kImproved, 7);
  ASSERT_TRUE(g.ok);
  EXPECT_TRUE(g.has_pose);
  const Pose error = fx.T_m_q.Inverse() * g.T_m_q;
  EXPECT_LT(error.translation().norm(), 1e-4);
  EXPECT_LT(error.AngleRad(), 1e-5);
  EXPECT_GT(g.diag.four_way, 200);
  EXPECT_EQ(g.diag.inliers, g.diag.in_band);
  EXPECT_LT(g.diag.rms_px, 1e-3);
  EXPECT_TRUE(g.information.allFinite());
  EXPECT_GT(g.information.determinant(), 0.0);
}

TEST(VerifyPair, InformationIsConsistentWithTheNoise) {
  std::mt19937_64 rng(2);
  GeometryConfig config;  // pixel sigma 1.0 (x 1.2^octave), disparity sigma 0.3
  test::ObserveOptions noisy;
  noisy.sigma_px = config.pixel_sigma_px;
  noisy.sigma_disparity_px = config.disparity_sigma_px;
  const int trials = 60;
  double nees_sum = 0.0;
  double t_err_sum = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    PairFixture fx(rng, 150, 20.0);  // points 2-20 m: disparities >= 3 px
    const EntryFeatures match =
        MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, noisy, rng));
    const EntryFeatures query =
        MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, noisy, rng));
    const GeometryResult g = VerifyPair(query, match, fx.camera, config, Mode::kImproved, trial);
    ASSERT_TRUE(g.ok) << "trial " << trial;
    const Vector6d delta = frontend::TangentError(g.T_m_q, fx.T_m_q);
    nees_sum += delta.dot(g.information * delta);
    t_err_sum += delta.head<3>().norm();
  }
  const double nees = nees_sum / trials;
  std::cout << "[ loop geometry ] mean NEES " << nees << " (6 expected), mean translation error "
            << 100.0 * t_err_sum / trials << " cm over " << trials << " trials\n";
  // 6 for a consistent information; measured 6.7: Z = fB/d is not linear in the disparity noise,
  // so the far points' depths are biased outward by ~(sigma_d/d)^2, which the first-order
  // covariance does not carry (standard error of the mean here: ~0.45).
  EXPECT_GT(nees, 4.5);
  EXPECT_LT(nees, 8.5);
}

TEST(VerifyPair, ToleratesOutliers) {
  std::mt19937_64 rng(3);
  PairFixture fx(rng);
  test::ObserveOptions noisy;
  noisy.sigma_px = 0.5;
  noisy.sigma_disparity_px = 0.2;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, noisy, rng));
  EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, noisy, rng));
  std::uniform_real_distribution<float> u(0.0f, 500.0f), v(0.0f, 270.0f);
  for (std::size_t i = 0; i < query.size(); i += 3) {  // a third of the query pixels moved
    query.keypoints[i].u_left = u(rng);
    query.keypoints[i].v_left = v(rng);
    query.keypoints[i].u_right = query.keypoints[i].u_left - 5.0f;
    query.keypoints[i].v_right = query.keypoints[i].v_left;
  }
  const GeometryResult g = VerifyPair(query, match, fx.camera, {}, Mode::kImproved, 11);
  ASSERT_TRUE(g.ok);
  const Pose error = fx.T_m_q.Inverse() * g.T_m_q;
  EXPECT_LT(error.translation().norm(), 0.03);
  EXPECT_LT(Deg(error.AngleRad()), 0.2);
  EXPECT_LT(g.diag.inliers, g.diag.in_band * 0.75);
  EXPECT_GT(g.diag.inliers, g.diag.in_band * 0.55);
}

TEST(VerifyPair, IsReproducibleForTheSameSeed) {
  std::mt19937_64 rng(4);
  PairFixture fx(rng);
  test::ObserveOptions noisy;
  noisy.sigma_px = 1.0;
  noisy.sigma_disparity_px = 0.3;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, noisy, rng));
  const EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, noisy, rng));
  const GeometryResult a = VerifyPair(query, match, fx.camera, {}, Mode::kImproved, 5);
  const GeometryResult b = VerifyPair(query, match, fx.camera, {}, Mode::kImproved, 5);
  ASSERT_TRUE(a.ok);
  EXPECT_EQ(a.T_m_q.translation(), b.T_m_q.translation());
  EXPECT_EQ(a.diag.inliers, b.diag.inliers);
}

TEST(VerifyPair, RejectsAnUnrelatedCandidateInEveryMode) {
  std::mt19937_64 rng(5);
  PairFixture fx(rng);
  PairFixture other(rng);  // same geometry, different (random) descriptors
  const test::ObserveOptions exact;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, exact, rng));
  const EntryFeatures query =
      MakeEntryFeatures(test::Observe(other.landmarks, fx.camera, fx.T_m_q, exact, rng));
  for (Mode mode : {Mode::kImproved, Mode::kFaithful, Mode::kMono}) {
    const GeometryResult g = VerifyPair(query, match, fx.camera, {}, mode, 1);
    EXPECT_FALSE(g.ok) << ToString(mode);
    EXPECT_LT(g.diag.matches_left, 20) << ToString(mode);
    EXPECT_EQ(g.diag.four_way, -1) << ToString(mode);
  }
}

TEST(VerifyPair, RejectsMatchesWithInconsistentGeometry) {
  std::mt19937_64 rng(6);
  PairFixture fx(rng);
  const test::ObserveOptions exact;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, exact, rng));
  EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, exact, rng));
  std::shuffle(query.keypoints.begin(), query.keypoints.end(), rng);  // descriptors keep order
  const GeometryResult g = VerifyPair(query, match, fx.camera, {}, Mode::kImproved, 1);
  EXPECT_FALSE(g.ok);
  EXPECT_GE(g.diag.in_band, 20);
  EXPECT_LT(g.diag.inliers, 20);
}

TEST(VerifyPair, FaithfulModeRecoversTheExactPoseWithoutInlierTest) {
  std::mt19937_64 rng(7);
  PairFixture fx(rng);
  const test::ObserveOptions exact;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, exact, rng));
  const EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, exact, rng));
  const GeometryResult g = VerifyPair(query, match, fx.camera, {}, Mode::kFaithful, 1);
  ASSERT_TRUE(g.ok);
  const Pose error = fx.T_m_q.Inverse() * g.T_m_q;
  EXPECT_LT(error.translation().norm(), 1e-3);
  EXPECT_EQ(g.diag.inliers, g.diag.in_band);
  EXPECT_TRUE(g.information.isZero());
}

TEST(VerifyPair, MonoModeAcceptsTheTruePairWithoutAPose) {
  std::mt19937_64 rng(8);
  PairFixture fx(rng);
  test::ObserveOptions noisy;
  noisy.sigma_px = 0.3;
  const EntryFeatures match =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_w_m, noisy, rng));
  const EntryFeatures query =
      MakeEntryFeatures(test::Observe(fx.landmarks, fx.camera, fx.T_m_q, noisy, rng));
  const GeometryResult g = VerifyPair(query, match, fx.camera, {}, Mode::kMono, 1);
  EXPECT_TRUE(g.ok);
  EXPECT_FALSE(g.has_pose);
  EXPECT_GT(g.diag.inliers, 100);
}

}  // namespace
}  // namespace furrow::loop

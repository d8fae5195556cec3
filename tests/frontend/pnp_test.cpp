// RANSAC PnP on synthetic points seen from a known pose: exact without noise, robust to
// outliers, and refusing inputs it cannot solve.
#include "furrow/frontend/pnp.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/synthetic_scene.hpp"
#include "support/test_camera.hpp"

namespace furrow::frontend {
namespace {

using testing::Scene;
using testing::TestCamera;

/// n points visible in the current camera at depths 2..30 m, expressed in frame m.
Scene MakeScene(std::size_t n, std::mt19937_64& rng) {
  return testing::MakeScene(TestCamera(), n, {}, rng);
}

double TranslationError(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}
double RotationError(const Pose& a, const Pose& b) {
  return (a.Inverse() * b).AngleRad();
}

TEST(PnpRansac, RecoversAKnownPoseFromNoiseFreePoints) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Scene scene = MakeScene(100, rng);
    const PnpResult result = SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {});
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(result.inliers.size(), 100u);
    EXPECT_LT(TranslationError(result.T_c_m, scene.T_m_c.Inverse()), 1e-6);
    EXPECT_LT(RotationError(result.T_c_m, scene.T_m_c.Inverse()), 1e-7);
  }
}

TEST(PnpRansac, RejectsOutliers) {
  std::mt19937_64 rng(11);
  Scene scene = MakeScene(200, rng);
  std::uniform_real_distribution<double> offset(20.0, 80.0);
  for (std::size_t i = 0; i < 60; ++i)
    scene.pixel[i] += Eigen::Vector2d(offset(rng), offset(rng));
  const PnpResult result = SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {});
  ASSERT_TRUE(result.ok);
  EXPECT_EQ(result.inliers.size(), 140u);
  for (const int i : result.inliers)
    EXPECT_GE(i, 60);
  EXPECT_LT(TranslationError(result.T_c_m, scene.T_m_c.Inverse()), 1e-6);
}

TEST(PnpRansac, IsDeterministic) {
  std::mt19937_64 rng(3);
  Scene scene = MakeScene(150, rng);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (Eigen::Vector2d& px : scene.pixel)
    px += Eigen::Vector2d(noise(rng), noise(rng));
  const PnpResult a = SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {});
  const PnpResult b = SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {});
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.T_c_m.Matrix4(), b.T_c_m.Matrix4());
}

TEST(PnpRansac, RefusesTooFewOrMismatchedInputs) {
  std::mt19937_64 rng(5);
  Scene scene = MakeScene(3, rng);
  EXPECT_FALSE(SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {}).ok);
  scene = MakeScene(10, rng);
  scene.pixel.pop_back();
  EXPECT_FALSE(SolvePnpRansac(scene.p_m, scene.pixel, TestCamera(), {}).ok);
}

}  // namespace
}  // namespace furrow::frontend

// Stereo pose refinement with noise: over 1000 seeded trials each, the normalised estimation
// error squared (NEES) averages the 6 degrees of freedom, so the information matrix the frontend
// hands to the pose graph is neither over- nor under-confident. Monte Carlo, 3000 refinements: in
// an executable of its own, label e2e (the sanitizer pass runs the rest of refine's tests).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "furrow/frontend/refine.hpp"
#include "refine_scene.hpp"

namespace furrow::frontend {
namespace {

using testing::MakeScene;
using testing::Observe;
using testing::Scene;
using testing::TestCamera;

/// Mean NEES over seeded trials of refinement from the true pose.
double MeanNees(int trials, double sigma_kf, std::uint64_t seed, const RefineOptions& options) {
  std::mt19937_64 rng(seed);
  double sum = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    const Scene scene = MakeScene(100, 15.0, rng);
    const RefineResult r =
        RefineStereoPose(Observe(scene, 0.5, sigma_kf, rng), scene.T_m_c, TestCamera(), options);
    const Vector6d delta = TangentError(r.T_m_c, scene.T_m_c);
    sum += delta.dot(r.information * delta);
  }
  return sum / trials;
}

// Outlier classification at the 99.9 % chi-square point: the default 95 % cut keeps the
// inliers that agree with the estimate's own error, which raises the NEES by about 10 %.
RefineOptions LooseCut() {
  RefineOptions options;
  options.outlier_chi2 = 16.27;
  return options;
}

TEST(RefineStereoPose, NeesAveragesSixWithExactPoints) {
  const double nees = MeanNees(1000, 0.0, 5, LooseCut());
  std::cout << "[ refine ] mean NEES, exact points: " << nees << " (expected 6)\n";
  EXPECT_NEAR(nees, 6.0, 0.4);
}

TEST(RefineStereoPose, NeesAveragesSixWithTriangulatedPoints) {
  // Triangulation is nonlinear in the disparity: about +0.3 over the linear prediction here.
  const double nees = MeanNees(1000, 0.5, 6, LooseCut());
  std::cout << "[ refine ] mean NEES, keyframe points triangulated with noise: " << nees
            << " (expected 6)\n";
  EXPECT_NEAR(nees, 6.0, 0.6);
}

TEST(RefineStereoPose, NeesStaysNearSixWithTheDefaultOutlierCut) {
  const double nees = MeanNees(1000, 0.5, 7, RefineOptions{});
  std::cout << "[ refine ] mean NEES, default config: " << nees << "\n";
  EXPECT_GT(nees, 5.0);
  EXPECT_LT(nees, 7.5);
}

}  // namespace
}  // namespace furrow::frontend

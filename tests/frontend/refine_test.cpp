// Stereo pose refinement on synthetic points with a known pose: exact without noise, outliers
// flagged, information in the documented tangent (numeric Jacobians). The NEES statistics are in
// refine_nees_test.cpp.
#include "furrow/frontend/refine.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "furrow/frontend/keyframe.hpp"
#include "refine_scene.hpp"

namespace furrow::frontend {
namespace {

using testing::MakeScene;
using testing::Observe;
using testing::Scene;
using testing::TestCamera;
using testing::Triangulate;

Pose Perturbed(const Pose& T, double metres, double radians) {
  return Pose(T.quaternion() * ExpSO3(Eigen::Vector3d(radians, -radians, 0.5 * radians)),
              T.translation() + Eigen::Vector3d(metres, 0.5 * metres, -metres));
}

TEST(RefineStereoPose, IsExactWithoutNoise) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 10; ++trial) {
    const Scene scene = MakeScene(80, 30.0, rng);
    const RefineResult r = RefineStereoPose(Observe(scene, 1.0, 1.0, rng, 0.0),
                                            Perturbed(scene.T_m_c, 0.05, 0.03), TestCamera(), {});
    EXPECT_EQ(r.inliers, 80);
    EXPECT_LT(TangentError(r.T_m_c, scene.T_m_c).norm(), 1e-9);
    EXPECT_LT(r.rms_px, 1e-8);
  }
}

TEST(RefineStereoPose, FlagsOutliersAndStaysExactOnTheRest) {
  std::mt19937_64 rng(2);
  const Scene scene = MakeScene(150, 30.0, rng);
  std::vector<StereoObservation> observations = Observe(scene, 1.0, 1.0, rng, 0.0);
  std::uniform_real_distribution<double> offset(8.0, 40.0);
  for (std::size_t i = 0; i < 40; ++i) {
    observations[i].z += Eigen::Vector3d(offset(rng), -offset(rng), offset(rng));
  }
  const RefineResult r =
      RefineStereoPose(observations, Perturbed(scene.T_m_c, 0.02, 0.01), TestCamera(), {});
  EXPECT_EQ(r.inliers, 110);
  for (std::size_t i = 0; i < observations.size(); ++i)
    EXPECT_EQ(r.inlier[i], i >= 40) << i;
  EXPECT_LT(TangentError(r.T_m_c, scene.T_m_c).norm(), 1e-9);
}

/// sum J^T W J with J by central differences of the residual under T = (R Exp(dth), t + dp).
Matrix6d NumericInformation(const std::vector<StereoObservation>& observations, const Pose& T) {
  const StereoCamera camera = TestCamera();
  Matrix6d information = Matrix6d::Zero();
  for (const StereoObservation& obs : observations) {
    Eigen::Matrix<double, 3, 6> J;
    for (int k = 0; k < 6; ++k) {
      Vector6d d = Vector6d::Zero();
      d(k) = 1e-6;
      auto project = [&](const Vector6d& delta) {
        const Pose Tp(T.quaternion() * ExpSO3(delta.tail<3>()), T.translation() + delta.head<3>());
        return ProjectStereo(camera, Tp.Inverse() * obs.p_m);
      };
      J.col(k) = (project(d) - project(-d)) / 2e-6;
    }
    const Eigen::Vector3d p_c = T.Inverse() * obs.p_m;
    const Eigen::Matrix3d A = ProjectStereoJacobian(camera, p_c) * T.rotation().transpose();
    const Eigen::Matrix3d cov = obs.cov_z + A * obs.cov_p_m * A.transpose();
    information += J.transpose() * cov.inverse() * J;
  }
  return information;
}

TEST(RefineStereoPose, InformationIsInTheDocumentedTangent) {
  std::mt19937_64 rng(3);
  const Scene scene = MakeScene(60, 20.0, rng);
  const std::vector<StereoObservation> observations = Observe(scene, 0.5, 0.5, rng);
  const RefineResult r = RefineStereoPose(observations, scene.T_m_c, TestCamera(), {});
  std::vector<StereoObservation> inliers;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (r.inlier[i]) inliers.push_back(observations[i]);
  }
  const Matrix6d numeric = NumericInformation(inliers, r.T_m_c);
  EXPECT_LT((r.information - numeric).norm(), 1e-5 * numeric.norm());
}

TEST(StereoPointCovariance, MatchesTheSpreadOfTriangulatedPoints) {
  const StereoCamera camera = TestCamera();
  const Eigen::Vector3d p(1.0, -0.5, 8.0);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.3);
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d e(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d d = Triangulate(camera, ProjectStereo(camera, p) + e) - p;
    sample += d * d.transpose() / n;
  }
  const Eigen::Matrix3d predicted =
      StereoPointCovariance(camera, p, 0.09 * Eigen::Matrix3d::Identity());
  EXPECT_LT((sample - predicted).norm(), 0.05 * predicted.norm());
}

TEST(StereoMeasurementCovariance, IsThatOfUvAndAnIndependentDisparity) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> uv(0.0, 0.2), disparity(0.0, 0.5);
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const double u = uv(rng), v = uv(rng), d = disparity(rng);
    const Eigen::Vector3d z(u, v, u - d);
    sample += z * z.transpose() / n;
  }
  EXPECT_LT((sample - StereoMeasurementCovariance(0.2, 0.5)).norm(), 0.01);
}

}  // namespace
}  // namespace furrow::frontend

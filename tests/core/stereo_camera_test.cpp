// Tests for furrow::StereoCamera: projection and back-projection, disparity and depth,
// validation of the calibration, and scaling for resized images.
#include "furrow/core/stereo_camera.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

namespace furrow {
namespace {

/// KITTI odometry sequence 00, rectified.
StereoCamera Kitti() {
  StereoCamera cam;
  cam.fx = 718.856;
  cam.fy = 718.856;
  cam.cx = 607.1928;
  cam.cy = 185.2157;
  cam.baseline_m = 0.5371657;
  cam.width = 1241;
  cam.height = 376;
  return cam;
}

/// A camera with different fx and fy so that swapped axes would show.
StereoCamera Anisotropic() {
  StereoCamera cam;
  cam.fx = 450.0;
  cam.fy = 400.0;
  cam.cx = 320.5;
  cam.cy = 240.25;
  cam.baseline_m = 0.12;
  cam.width = 640;
  cam.height = 480;
  return cam;
}

Eigen::Vector3d RandomPointInFront(std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-20.0, 20.0), z(0.5, 80.0);
  return Eigen::Vector3d(xy(rng), xy(rng), z(rng));
}

TEST(StereoCamera, ProjectKnownPoint) {
  const StereoCamera cam = Anisotropic();
  const auto uv = cam.Project(Eigen::Vector3d(1.0, -0.5, 2.0));
  ASSERT_TRUE(uv.has_value());
  EXPECT_DOUBLE_EQ(uv->x(), 450.0 * 0.5 + 320.5);
  EXPECT_DOUBLE_EQ(uv->y(), 400.0 * -0.25 + 240.25);
  const auto centre = cam.Project(Eigen::Vector3d(0.0, 0.0, 7.0));
  ASSERT_TRUE(centre.has_value());
  EXPECT_EQ(*centre, Eigen::Vector2d(cam.cx, cam.cy));
}

TEST(StereoCamera, ProjectMatchesK) {
  std::mt19937 rng(11);
  const StereoCamera cam = Anisotropic();
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p = RandomPointInFront(rng);
    const Eigen::Vector3d h = cam.K() * p;
    const auto uv = cam.Project(p);
    ASSERT_TRUE(uv.has_value());
    ASSERT_LT((*uv - h.hnormalized()).norm(), 1e-10);
  }
}

TEST(StereoCamera, ProjectRejectsPointsBehindOrOnThePlane) {
  const StereoCamera cam = Kitti();
  EXPECT_FALSE(cam.Project(Eigen::Vector3d(1.0, 1.0, 0.0)).has_value());
  EXPECT_FALSE(cam.Project(Eigen::Vector3d(1.0, 1.0, -3.0)).has_value());
  EXPECT_FALSE(cam.Project(Eigen::Vector3d(1.0, 1.0, std::nan(""))).has_value());
  EXPECT_FALSE(cam.ProjectRight(Eigen::Vector3d(1.0, 1.0, -3.0)).has_value());
}

TEST(StereoCamera, ProjectBackProjectRoundTrip) {
  std::mt19937 rng(12);
  for (const StereoCamera& cam : {Kitti(), Anisotropic()}) {
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d p = RandomPointInFront(rng);
      const auto left = cam.Project(p);
      const auto right = cam.ProjectRight(p);
      ASSERT_TRUE(left && right);
      const double d = left->x() - right->x();
      const auto back = cam.BackProject(*left, d);
      ASSERT_TRUE(back.has_value());
      ASSERT_LT((*back - p).norm(), 1e-11 * p.norm());
      ASSERT_LT((cam.BackProjectDepth(*left, p.z()) - p).norm(), 1e-12 * p.norm());
    }
  }
}

TEST(StereoCamera, ProjectRightGivesDisparityFbOverZOnTheSameRow) {
  std::mt19937 rng(13);
  const StereoCamera cam = Kitti();
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = RandomPointInFront(rng);
    const auto left = cam.Project(p);
    const auto right = cam.ProjectRight(p);
    ASSERT_TRUE(left && right);
    const double expected = cam.fx * cam.baseline_m / p.z();
    ASSERT_NEAR(left->x() - right->x(), expected, 1e-12 * cam.width);
    ASSERT_GT(left->x(), right->x());  // the right camera sits at +x: points shift left
    ASSERT_EQ(left->y(), right->y());
    ASSERT_NEAR(cam.DisparityFromDepth(p.z()), expected, 1e-12 * expected);
  }
}

TEST(StereoCamera, RightImageIsTheLeftCameraShiftedByTheBaseline) {
  // A point seen by the right camera at (X - b, Y, Z) in its own frame projects with the same K.
  const StereoCamera cam = Anisotropic();
  const Eigen::Vector3d p(1.3, -0.7, 4.2);
  const auto right = cam.ProjectRight(p);
  const auto shifted = cam.Project(p - Eigen::Vector3d(cam.baseline_m, 0.0, 0.0));
  ASSERT_TRUE(right && shifted);
  EXPECT_LT((*right - *shifted).norm(), 1e-12);
}

TEST(StereoCamera, DepthFromDisparity) {
  const StereoCamera cam = Kitti();
  EXPECT_DOUBLE_EQ(cam.Bf(), 718.856 * 0.5371657);
  const auto z = cam.DepthFromDisparity(38.6);
  ASSERT_TRUE(z.has_value());
  EXPECT_NEAR(*z, 718.856 * 0.5371657 / 38.6, 1e-12);
  EXPECT_NEAR(cam.DisparityFromDepth(*z), 38.6, 1e-12);
  for (double d : {0.0, -1.0, -1e-9, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_FALSE(cam.DepthFromDisparity(d).has_value()) << d;
    EXPECT_FALSE(cam.BackProject(Eigen::Vector2d(100.0, 100.0), d).has_value()) << d;
  }
}

TEST(StereoCamera, ValidateAcceptsAGoodCalibration) {
  EXPECT_EQ(Kitti().Validate(), "");
  EXPECT_EQ(Anisotropic().Validate(), "");
}

TEST(StereoCamera, ValidateRejectsBadBaseline) {
  for (double b : {0.0, -0.1}) {
    StereoCamera cam = Kitti();
    cam.baseline_m = b;
    const std::string why = cam.Validate();
    EXPECT_NE(why.find("baseline"), std::string::npos) << "baseline " << b << ": " << why;
  }
}

TEST(StereoCamera, ValidateRejectsBadFocalLength) {
  for (double f : {0.0, -500.0}) {
    StereoCamera a = Kitti();
    a.fx = f;
    EXPECT_NE(a.Validate().find("focal"), std::string::npos) << a.Validate();
    StereoCamera b = Kitti();
    b.fy = f;
    EXPECT_NE(b.Validate().find("focal"), std::string::npos) << b.Validate();
  }
}

TEST(StereoCamera, ValidateRejectsNanAndInf) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double StereoCamera::*field : {&StereoCamera::fx, &StereoCamera::fy, &StereoCamera::cx,
                                      &StereoCamera::cy, &StereoCamera::baseline_m}) {
    for (double bad : {nan, inf, -inf}) {
      StereoCamera cam = Kitti();
      cam.*field = bad;
      EXPECT_NE(cam.Validate(), "") << bad;
    }
  }
}

TEST(StereoCamera, ValidateRejectsBadImageSize) {
  for (int bad : {0, -1}) {
    StereoCamera w = Kitti();
    w.width = bad;
    EXPECT_NE(w.Validate().find("size"), std::string::npos) << w.Validate();
    StereoCamera h = Kitti();
    h.height = bad;
    EXPECT_NE(h.Validate().find("size"), std::string::npos) << h.Validate();
  }
  EXPECT_NE(StereoCamera().Validate(), "");  // all zeros by default
}

TEST(StereoCamera, ValidateRejectsAnImplausibleCalibration) {
  // Values that parse and are positive, but that no real rig has (issue 19: fx 1e12 or a
  // nanometre baseline made `furrow run` work for minutes on nothing).
  const auto why = [](void (*edit)(StereoCamera*)) {
    StereoCamera cam = Kitti();
    edit(&cam);
    return cam.Validate();
  };
  EXPECT_NE(why([](StereoCamera* c) { c->fx = 1e12; }).find("field of view"), std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->fx = c->fy = 1.0; }).find("field of view"),
            std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->fy = 100.0 * c->fx; }).find("differ"), std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->cx = 1e6; }).find("principal point"), std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->cy = -1e4; }).find("principal point"), std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->baseline_m = 1e-9; }).find("baseline 1e-09 m"),
            std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->baseline_m = 1e4; }).find("baseline"), std::string::npos);
  EXPECT_NE(why([](StereoCamera* c) { c->width = 1000000; }).find("image size"), std::string::npos);
  // The limits themselves are plausible: a 170 deg fisheye-like pinhole, a 2 deg telephoto, a
  // 5 mm and a 50 m baseline.
  EXPECT_EQ(
      why([](StereoCamera* c) { c->fx = c->fy = 0.5 * c->width / std::tan(85.0 * M_PI / 180); }),
      "");
  EXPECT_EQ(why([](StereoCamera* c) { c->fx = c->fy = 0.5 * c->width / std::tan(M_PI / 180); }),
            "");
  EXPECT_EQ(why([](StereoCamera* c) { c->baseline_m = 0.005; }), "");
  EXPECT_EQ(why([](StereoCamera* c) { c->baseline_m = 50.0; }), "");
}

TEST(StereoCamera, InImage) {
  const StereoCamera cam = Anisotropic();
  EXPECT_TRUE(cam.InImage(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(cam.InImage(Eigen::Vector2d(639.0, 479.0)));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(-0.01, 10.0)));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(10.0, -0.01)));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(639.01, 10.0)));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(10.0, 479.01)));
  EXPECT_TRUE(cam.InImage(Eigen::Vector2d(5.0, 5.0), 5.0));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(4.9, 100.0), 5.0));
  EXPECT_FALSE(cam.InImage(Eigen::Vector2d(634.1, 100.0), 5.0));
}

TEST(StereoCamera, ScaledKeepsBaselineAndScalesPixels) {
  const StereoCamera cam = Kitti();
  const StereoCamera half = cam.Scaled(0.5);
  EXPECT_DOUBLE_EQ(half.fx, cam.fx * 0.5);
  EXPECT_DOUBLE_EQ(half.fy, cam.fy * 0.5);
  EXPECT_EQ(half.baseline_m, cam.baseline_m);
  EXPECT_EQ(half.width, 621);  // 620.5 rounds away from zero
  EXPECT_EQ(half.height, 188);
  EXPECT_EQ(half.Validate(), "");
  // Pixel-centre convention: the centre of pixel u maps to (u + 0.5) s - 0.5.
  std::mt19937 rng(14);
  for (double s : {0.5, 0.25, 2.0, 1.0 / 3.0}) {
    const StereoCamera sc = cam.Scaled(s);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d p = RandomPointInFront(rng);
      const auto uv = cam.Project(p);
      const auto uv_s = sc.Project(p);
      ASSERT_TRUE(uv && uv_s);
      const Eigen::Vector2d expected = (uv->array() + 0.5) * s - 0.5;
      ASSERT_LT((*uv_s - expected).norm(), 1e-10);
      ASSERT_NEAR(sc.DisparityFromDepth(p.z()), s * cam.DisparityFromDepth(p.z()), 1e-10);
    }
  }
}

TEST(StereoCamera, ScaledByOneIsIdentityAndScalingInverts) {
  const StereoCamera cam = Anisotropic();
  const StereoCamera same = cam.Scaled(1.0);
  EXPECT_EQ(same.fx, cam.fx);
  EXPECT_EQ(same.cx, cam.cx);
  EXPECT_EQ(same.cy, cam.cy);
  EXPECT_EQ(same.width, cam.width);
  const StereoCamera back = cam.Scaled(2.0).Scaled(0.5);
  EXPECT_DOUBLE_EQ(back.fx, cam.fx);
  EXPECT_DOUBLE_EQ(back.fy, cam.fy);
  EXPECT_NEAR(back.cx, cam.cx, 1e-12);
  EXPECT_NEAR(back.cy, cam.cy, 1e-12);
  EXPECT_EQ(back.width, cam.width);
  EXPECT_EQ(back.height, cam.height);
}

}  // namespace
}  // namespace furrow

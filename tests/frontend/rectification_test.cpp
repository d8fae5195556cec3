// Calibration health (frontend/rectification.hpp): the residual model, and the monitor on
// synthetic textured pairs whose right image carries a known rectification residual: it is
// estimated, corrected, converges to the truth; a perfect pair is left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "furrow/frontend/features.hpp"
#include "furrow/frontend/rectification.hpp"
#include "support/test_camera.hpp"

namespace furrow::frontend {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Gaussian blobs of random size, position and contrast: a texture that can be evaluated at any
/// point, so that both images are rendered exactly (no resampling, whose phase error would bias
/// a sub-pixel measurement by a few hundredths of a pixel).
struct Blob {
  double x, y, sigma, amplitude;
};

std::vector<Blob> Blobs(cv::Size size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-20.0, size.width + 40.0), y(-20.0, size.height + 20.0),
      sigma(1.2, 3.5), amplitude(-60.0, 60.0);
  std::vector<Blob> blobs(static_cast<std::size_t>(size.area() / 40));
  for (Blob& b : blobs)
    b = {x(rng), y(rng), sigma(rng), amplitude(rng)};
  return blobs;
}

/// The image of the blobs seen through `to_texture` (pixel -> texture coordinates, affine).
cv::Mat Render(const std::vector<Blob>& blobs, cv::Size size, const cv::Matx23d& to_texture) {
  const cv::Matx22d A(to_texture(0, 0), to_texture(0, 1), to_texture(1, 0), to_texture(1, 1));
  const cv::Matx22d Ai = A.inv();
  const cv::Vec2d t(to_texture(0, 2), to_texture(1, 2));
  cv::Mat sum(size, CV_64F, cv::Scalar(128.0));
  for (const Blob& b : blobs) {
    const cv::Vec2d c = Ai * (cv::Vec2d(b.x, b.y) - t);  // the blob's centre in this image
    const int r = static_cast<int>(std::ceil(4.0 * b.sigma)) + 1;
    for (int v = std::max(0, cvFloor(c(1)) - r); v <= std::min(size.height - 1, cvFloor(c(1)) + r);
         ++v) {
      for (int u = std::max(0, cvFloor(c(0)) - r); u <= std::min(size.width - 1, cvFloor(c(0)) + r);
           ++u) {
        const cv::Vec2d q = A * cv::Vec2d(u, v) + t - cv::Vec2d(b.x, b.y);
        sum.at<double>(v, u) += b.amplitude * std::exp(-q.dot(q) / (2.0 * b.sigma * b.sigma));
      }
    }
  }
  cv::Mat out;
  sum.convertTo(out, CV_8U);
  return out;
}

struct Pair {
  cv::Mat left, right;
};

/// A fronto-parallel textured scene at disparity d seen by a rig whose right image has residual
/// r: right(p) = left(A^-1 (p - t) + (d, 0)) with p_actual = A p_ideal + t.
Pair MakePair(const StereoCamera& camera, unsigned seed, double d, const RectificationResidual& r) {
  const cv::Size size(camera.width, camera.height);
  const std::vector<Blob> blobs = Blobs(size, seed);
  const cv::Point2d o = r.Apply(camera, {0, 0}), ex = r.Apply(camera, {1, 0}) - o,
                    ey = r.Apply(camera, {0, 1}) - o;
  const cv::Matx22d Ai = cv::Matx22d(ex.x, ey.x, ex.y, ey.y).inv();
  const cv::Vec2d t = -(Ai * cv::Vec2d(o.x, o.y));
  const cv::Matx23d right(Ai(0, 0), Ai(0, 1), t(0) + d, Ai(1, 0), Ai(1, 1), t(1));
  return {Render(blobs, size, cv::Matx23d(1, 0, 0, 0, 1, 0)), Render(blobs, size, right)};
}

/// Feeds `keyframes` textured pairs with residual `truth` through the monitor as the odometry
/// does (correct the right image, extract, match, measure).
RectificationHealth Monitor(const RectificationResidual& truth, int keyframes,
                            const RectificationConfig& config = {}) {
  const StereoCamera camera = testing::HalfScaleSimCamera();
  RectificationMonitor monitor(camera, config);
  StereoMatchConfig stereo;
  stereo.min_depth_m = 0.5;
  for (int k = 0; k < keyframes; ++k) {
    const Pair pair = MakePair(camera, 100u + static_cast<unsigned>(k), 9.0 + 0.37 * k, truth);
    const cv::Mat& left = pair.left;
    const cv::Mat right = monitor.Correct(pair.right);
    const FeatureSet fl = ExtractOrb(left, OrbConfig{});
    const FeatureSet fr = ExtractOrb(right, OrbConfig{});
    const StereoFeatures matches = MatchStereo(fl, fr, left, right, camera, stereo);
    monitor.AddKeyframe(left, right, matches, 10L * k);
  }
  return monitor.health();
}

TEST(RectificationResidual, DisplacementOfEachParameter) {
  const StereoCamera camera = testing::HalfScaleSimCamera();
  const cv::Point2d c(camera.cx, camera.cy);
  RectificationResidual r;
  EXPECT_EQ(r.MaxDisplacementPx(camera), 0.0);
  r.dy_px = 0.5;
  EXPECT_NEAR(r.Apply(camera, c).y - c.y, 0.5, 1e-12);
  EXPECT_NEAR(r.MaxDisplacementPx(camera), 0.5, 1e-12);
  r = {};
  r.roll_rad = 1e-3;  // a point right of the centre moves down by roll * x
  const cv::Point2d p = r.Apply(camera, c + cv::Point2d(200, 0));
  EXPECT_NEAR(p.y - c.y, 200 * std::sin(1e-3), 1e-9);
  const double corner = std::hypot(camera.cx, camera.cy);
  EXPECT_NEAR(r.MaxDisplacementPx(camera), corner * 1e-3, 0.01);
  r = {};
  r.scale = 1e-3;  // stretches rows only: a horizontal mismatch is not observable
  EXPECT_NEAR(r.Apply(camera, c + cv::Point2d(0, 100)).y - c.y, 100.1, 1e-9);
  EXPECT_NEAR(r.Apply(camera, c + cv::Point2d(200, 0)).x - c.x, 200.0, 1e-9);
  EXPECT_NEAR(r.Apply(camera, c + cv::Point2d(200, 0)).y - c.y, 0.0, 1e-9);
}

TEST(RectificationMonitor, EstimatesAndCorrectsAResidual) {
  RectificationResidual truth;
  truth.dy_px = 0.6;
  truth.roll_rad = 0.05 * kDeg;
  truth.scale = 5e-4;
  const RectificationHealth h = Monitor(truth, 12);
  std::cout << "[ rectification ] truth dy 0.6 px, roll 0.05 deg, scale 5e-4: " << h.Describe()
            << "\n";
  EXPECT_TRUE(h.correcting);
  EXPECT_TRUE(h.warn);
  // The correction resamples the right image bilinearly, whose phase error leaves a few
  // thousandths of a pixel; issue 17 asks for 0.1 px and 0.01 deg.
  EXPECT_NEAR(h.estimate.dy_px, truth.dy_px, 0.02);
  EXPECT_NEAR(h.estimate.roll_rad, truth.roll_rad, 0.003 * kDeg);
  EXPECT_NEAR(h.estimate.scale, truth.scale, 1e-4);
  EXPECT_NEAR(h.applied.dy_px, h.estimate.dy_px, 0.01);
  EXPECT_GT(h.first_corrected_frame, 0);
}

TEST(RectificationMonitor, LeavesAPerfectPairAlone) {
  const RectificationHealth h = Monitor({}, 8);
  std::cout << "[ rectification ] perfect pair: " << h.Describe() << "\n";
  EXPECT_FALSE(h.correcting);
  EXPECT_FALSE(h.warn);
  EXPECT_GT(h.points, 400);
  EXPECT_LT(h.estimate.MaxDisplacementPx(testing::HalfScaleSimCamera()), 0.05);
  EXPECT_EQ(h.first_corrected_frame, -1);
}

TEST(RectificationMonitor, MeasuresWithoutCorrectingWhenToldSo) {
  RectificationResidual truth;
  truth.dy_px = -0.4;
  RectificationConfig config;
  config.correct = false;
  const RectificationHealth h = Monitor(truth, 6, config);
  EXPECT_FALSE(h.correcting);
  EXPECT_TRUE(h.warn);
  EXPECT_NEAR(h.estimate.dy_px, -0.4, 0.05);
  EXPECT_EQ(h.applied.dy_px, 0.0);
}

TEST(RectificationMonitor, NothingMeasuredWhenDisabled) {
  RectificationResidual truth;
  truth.dy_px = 0.8;
  RectificationConfig config;
  config.estimate = false;
  const RectificationHealth h = Monitor(truth, 2, config);
  EXPECT_EQ(h.points, 0);
  EXPECT_FALSE(h.correcting);
  EXPECT_EQ(h.Describe(), "not measured");
}

}  // namespace
}  // namespace furrow::frontend

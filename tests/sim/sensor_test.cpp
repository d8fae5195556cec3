// The camera model (sensor_model.hpp): each effect does what its key says, measured on small
// images against the ideal camera; the ideal preset is today's exact images bit for bit; the
// realistic images do not depend on the thread count; bad values are rejected by key.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "furrow/core/errors.hpp"
#include "furrow/sim/simulator.hpp"
#include "sensor.hpp"
#include "support/images.hpp"

namespace furrow::sim {
namespace {

constexpr std::size_t kFrame = 100;  // t = 10 s: driving along a crop row

SensorModel Ideal() {
  return PresetModel(SensorPreset::kIdeal);
}

SimConfig Config(const SensorModel& model, double scale = 0.25) {
  SimConfig c;
  c.sensor = model;
  c.scale = scale;
  c.duration_s = 12.0;
  c.threads = 1;
  return c;
}

std::uint64_t Fnv(const cv::Mat& image, std::uint64_t h = 1469598103934665603ULL) {
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x)
      h = (h ^ image.at<std::uint8_t>(y, x)) * 1099511628211ULL;
  }
  return h;
}

cv::Mat AsFloat(const cv::Mat& image) {
  cv::Mat f;
  image.convertTo(f, CV_32F);
  return f;
}

/// Mean of b / a over a window where a is bright enough for a ratio.
double MeanRatio(const cv::Mat& a, const cv::Mat& b, cv::Rect window) {
  double sum = 0.0;
  int n = 0;
  for (int y = window.y; y < window.y + window.height; ++y) {
    for (int x = window.x; x < window.x + window.width; ++x) {
      const double va = a.at<std::uint8_t>(y, x), vb = b.at<std::uint8_t>(y, x);
      if (va < 40.0 || va > 250.0) continue;
      sum += vb / va, ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

TEST(SensorModel, PresetsAndKeys) {
  EXPECT_EQ(NearestPreset(SensorModel{}), SensorPreset::kRealistic);
  EXPECT_EQ(NearestPreset(Ideal()), SensorPreset::kIdeal);
  SensorModel almost_ideal = Ideal();
  almost_ideal.vignetting = 0.3;
  EXPECT_EQ(NearestPreset(almost_ideal), SensorPreset::kIdeal);
  std::set<std::string> keys;
  for (const Field<SensorModel>& f : SensorModelFields()) {
    EXPECT_TRUE(keys.insert(f.spec.key).second) << f.spec.key;
    EXPECT_FALSE(f.spec.doc.empty()) << f.spec.key;
    EXPECT_TRUE(f.spec.range.Contains(std::get<double>(f.get(SensorModel{})))) << f.spec.key;
    EXPECT_TRUE(f.spec.range.Contains(std::get<double>(f.get(Ideal())))) << f.spec.key;
  }
  EXPECT_EQ(keys.size(), 12u);
  EXPECT_EQ(NearestPreset(SimConfig{}.sensor), SensorPreset::kRealistic) << "the default";
  EXPECT_NO_THROW(Validate(Config(SensorModel{})));
}

// Hashes of the images rendered before the camera model existed (noise_sigma 0 and 2,
// exposure_jitter 0 and 0.1): the ideal preset must keep them. A deliberate change of the
// renderer updates them.
TEST(SensorModel, IdealIsTheExactImageBitForBit) {
  const std::uint64_t expected[2][2] = {{0x6c9b6e58921224b7ULL, 0xaec56bc435e601fdULL},
                                        {0x34276fb9c604f127ULL, 0x69559cc80881822eULL}};
  for (int noisy = 0; noisy < 2; ++noisy) {
    SimConfig c = Config(Ideal());
    c.duration_s = 1.0;
    if (noisy) c.sensor.noise_sigma = 2.0, c.sensor.exposure_jitter = 0.1;
    const Simulator sim(c);
    const std::size_t frames[2] = {0, 7};
    for (int k = 0; k < 2; ++k) {
      const SimFrame f = sim.Render(frames[k]);
      EXPECT_EQ(Fnv(f.stereo.right, Fnv(f.stereo.left)), expected[noisy][k])
          << "noisy " << noisy << ", frame " << frames[k];
    }
  }
}

TEST(SensorModel, NoiseMatchesReadPlusShotNoise) {
  SensorModel noisy = Ideal();
  noisy.noise_sigma = 2.0;
  noisy.shot_noise_gain = 0.04;
  const SimFrame a = Simulator(Config(Ideal())).Render(kFrame);
  const SimFrame b = Simulator(Config(noisy)).Render(kFrame);
  double measured = 0.0, model = 0.0;
  int n = 0;
  for (int y = 0; y < a.stereo.left.rows; ++y) {
    for (int x = 0; x < a.stereo.left.cols; ++x) {
      const double va = a.stereo.left.at<std::uint8_t>(y, x);
      if (va < 10.0 || va > 240.0) continue;  // away from clipping
      const double d = b.stereo.left.at<std::uint8_t>(y, x) - va;
      measured += d * d;
      model += noisy.noise_sigma * noisy.noise_sigma + noisy.shot_noise_gain * va + 1.0 / 6.0;
      ++n;
    }
  }
  ASSERT_GT(n, 10000);
  const double sigma = std::sqrt(measured / n), expected = std::sqrt(model / n);
  std::cout << "[ sensor ] noise sigma " << sigma << " measured, " << expected << " model\n";
  EXPECT_NEAR(sigma, expected, 0.05 * expected);
  // At mid-gray the realistic preset's sigma is about 3 gray levels.
  const SensorModel r;
  EXPECT_NEAR(std::sqrt(r.noise_sigma * r.noise_sigma + r.shot_noise_gain * 128.0), 3.0, 0.1);
}

TEST(SensorModel, VignettingDarkensTheCornersByItsValue) {
  SensorModel vignetted = Ideal();
  vignetted.vignetting = 0.25;
  const SimFrame a = Simulator(Config(Ideal())).Render(kFrame);
  const SimFrame b = Simulator(Config(vignetted)).Render(kFrame);
  const cv::Mat& la = a.stereo.left;
  const cv::Mat& lb = b.stereo.left;
  const int W = la.cols, H = la.rows;
  const double centre = MeanRatio(la, lb, {W / 2 - 4, H / 2 - 4, 8, 8});
  const double corner = MeanRatio(la, lb, {W - 3, H - 3, 3, 3});  // bottom right, on the ground
  std::cout << "[ sensor ] vignetting: centre " << centre << ", corner " << corner << "\n";
  EXPECT_NEAR(centre, 1.0, 0.01);
  EXPECT_NEAR(corner / centre, 0.75, 0.02);
}

TEST(SensorModel, RightGainIsTheRatioAndExposureDriftsSmoothly) {
  SensorModel gains = Ideal();
  gains.right_gain = 0.95;
  const SimFrame a = Simulator(Config(Ideal())).Render(kFrame);
  const SimFrame b = Simulator(Config(gains)).Render(kFrame);
  EXPECT_TRUE(furrow::testing::SameImage(a.stereo.left, b.stereo.left));
  const cv::Rect all(0, 0, a.stereo.right.cols, a.stereo.right.rows);
  EXPECT_NEAR(MeanRatio(a.stereo.right, b.stereo.right, all), 0.95, 0.005);

  // The drift: bounded by its amplitude, smooth from frame to frame, but it does wander.
  const SensorModel r;
  double lo = 1.0, hi = -1.0, max_step = 0.0, previous = ExposureDrift(r, 7, 0.0);
  for (int i = 1; i <= 1200; ++i) {
    const double d = ExposureDrift(r, 7, 0.1 * i);
    lo = std::min(lo, d), hi = std::max(hi, d);
    max_step = std::max(max_step, std::abs(d - previous));
    previous = d;
  }
  EXPECT_GE(lo, -r.exposure_drift);
  EXPECT_LE(hi, r.exposure_drift);
  EXPECT_GT(hi - lo, r.exposure_drift);  // over two minutes it covers more than half its range
  EXPECT_LT(max_step, 0.01);             // under 1 % from one frame to the next
  EXPECT_NE(ExposureDrift(r, 7, 5.0), ExposureDrift(r, 8, 5.0)) << "seeded";
}

TEST(MotionBlur, SmearsAlongTheImageMotion) {
  // A bright column at x = 32, 10 m away; f = 100 px: 0.4 m sideways is 4 px of image motion.
  cv::Mat radiance(8, 64, CV_32FC1, cv::Scalar(0.0f)), depth(8, 64, CV_32FC1, cv::Scalar(10.0f));
  radiance.col(32).setTo(1.0f);
  StereoCamera cam;
  cam.fx = cam.fy = 100.0, cam.cx = 31.5, cam.cy = 3.5, cam.width = 64, cam.height = 8;
  const Pose still;
  // T_e_c: at the end the camera sits 0.4 m to the left, so the column moves 4 px right.
  const Pose moved(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.4, 0.0, 0.0));
  auto profile = [&](const Pose& T_s_c, const Pose& T_e_c, double* centroid, int* lo, int* hi) {
    cv::Mat out;
    MotionBlur(radiance, depth, cam, T_s_c, T_e_c, 1, &out);
    double mass = 0.0, moment = 0.0;
    *lo = 64, *hi = -1;
    for (int x = 0; x < 64; ++x) {
      const double v = out.at<float>(4, x);
      mass += v, moment += v * x;
      if (v > 1e-4) *lo = std::min(*lo, x), *hi = std::max(*hi, x);
    }
    *centroid = moment / mass;
    return mass;
  };
  double centroid = 0.0;
  int lo = 0, hi = 0;
  // Still for the first half of the exposure, 4 px right in the second: half the light stays on
  // the column, half is smeared over the 4 px to its right.
  EXPECT_NEAR(profile(still, moved, &centroid, &lo, &hi), 1.0, 0.05);
  EXPECT_NEAR(centroid, 33.0, 0.2);
  EXPECT_EQ(lo, 32);
  EXPECT_EQ(hi, 36);
  // Symmetric exposure: centred on the column, 8 px long.
  EXPECT_NEAR(profile(moved.Inverse(), moved, &centroid, &lo, &hi), 1.0, 0.05);
  EXPECT_NEAR(centroid, 32.0, 0.2);
  EXPECT_EQ(lo, 28);
  EXPECT_EQ(hi, 36);
  // The sky (depth 0) does not move with a translation.
  cv::Mat out;
  MotionBlur(radiance, cv::Mat(8, 64, CV_32FC1, cv::Scalar(0.0f)), cam, moved.Inverse(), moved, 1,
             &out);
  EXPECT_EQ(cv::norm(out, radiance, cv::NORM_INF), 0.0);
}

TEST(MotionBlur, ExposureEndsFollowTheTrajectory) {
  const Simulator sim(Config(Ideal()));
  const Trajectory& gt = sim.GroundTruth();
  const double speed = (gt[kFrame + 1].pose.translation() - gt[kFrame].pose.translation()).norm() /
                       (gt[kFrame + 1].t_s - gt[kFrame].t_s);
  ASSERT_GT(speed, 0.5);
  const auto [T_s_c, T_e_c] = ExposureEnds(gt, kFrame, 0.05);
  // Driving forward (+z): at the end the camera is ahead, so the middle camera's points are
  // nearer (-z) in the end camera, farther in the start camera.
  EXPECT_NEAR(T_e_c.translation().z(), -speed * 0.025, 0.1 * speed * 0.025);
  EXPECT_NEAR(T_s_c.translation().z(), speed * 0.025, 0.1 * speed * 0.025);
  // With blur, the image changes; the depth and ground truth do not.
  SensorModel blurred = Ideal();
  blurred.exposure_ms = 50.0;
  const SimFrame a = sim.Render(kFrame), b = Simulator(Config(blurred)).Render(kFrame);
  EXPECT_TRUE(furrow::testing::SameImage(a.depth, b.depth));
  EXPECT_FALSE(furrow::testing::SameImage(a.stereo.left, b.stereo.left));
  EXPECT_EQ(a.T_w_c.Matrix4(), b.T_w_c.Matrix4());
}

/// The ideal right image warped as the residual says: the real right camera (cy + dy, focal
/// (1 + m), rolled by `roll` about its axis) sees a nominal pixel's point at the returned map.
cv::Mat WarpByResidual(const cv::Mat& ideal, const StereoCamera& cam, double dy, double roll,
                       double m) {
  cv::Mat map_x(ideal.size(), CV_32FC1), map_y(ideal.size(), CV_32FC1);
  const double c = std::cos(roll), s = std::sin(roll);
  for (int v = 0; v < ideal.rows; ++v) {
    for (int u = 0; u < ideal.cols; ++u) {
      // Normalised coordinates in the real camera, then back to the nominal camera: p_r =
      // R_z(roll) p_real.
      const double xr = (u - cam.cx) / (cam.fx * (1 + m)),
                   yr = (v - cam.cy - dy) / (cam.fy * (1 + m));
      map_x.at<float>(v, u) = static_cast<float>(cam.cx + cam.fx * (c * xr - s * yr));
      map_y.at<float>(v, u) = static_cast<float>(cam.cy + cam.fy * (s * xr + c * yr));
    }
  }
  cv::Mat out;
  cv::remap(AsFloat(ideal), out, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

TEST(SensorModel, RectificationResidualMovesTheRightImageOnly) {
  SensorModel residual = Ideal();
  residual.right_dy_px = 4.0;  // 2 px at scale 0.5
  residual.right_roll_deg = 1.0;
  residual.right_focal_mismatch = 0.005;
  const Simulator ideal_sim(Config(Ideal(), 0.5));
  const SimFrame a = ideal_sim.Render(kFrame);
  const SimFrame b = Simulator(Config(residual, 0.5)).Render(kFrame);
  EXPECT_TRUE(furrow::testing::SameImage(a.stereo.left, b.stereo.left));
  const StereoCamera& cam = ideal_sim.Camera();
  const double dy = 2.0, roll = std::acos(-1.0) / 180.0, m = 0.005;
  const cv::Rect inner(8, 8, cam.width - 16, cam.height - 16);
  auto error = [&](const cv::Mat& predicted) {
    return cv::norm(predicted(inner), AsFloat(b.stereo.right)(inner), cv::NORM_L1) / inner.area();
  };
  const double right = error(WarpByResidual(a.stereo.right, cam, dy, roll, m));
  const double none = error(AsFloat(a.stereo.right));
  const double opposite_dy = error(WarpByResidual(a.stereo.right, cam, -dy, roll, m));
  const double opposite_roll = error(WarpByResidual(a.stereo.right, cam, dy, -roll, m));
  const double no_focal = error(WarpByResidual(a.stereo.right, cam, dy, roll, 0.0));
  std::cout << "[ sensor ] rectification residual, mean |error|: predicted " << right << ", none "
            << none << ", -dy " << opposite_dy << ", -roll " << opposite_roll << ", no focal "
            << no_focal << "\n";
  EXPECT_LT(right, 0.5 * none);
  EXPECT_LT(right, 0.6 * opposite_dy);
  EXPECT_LT(right, 0.6 * opposite_roll);
  EXPECT_LT(right, no_focal);
}

TEST(SensorModel, RealisticImagesDoNotDependOnTheThreadCount) {
  SimConfig one = Config(SensorModel{}), three = one;
  three.threads = 3;
  const SimFrame a = Simulator(one).Render(kFrame), b = Simulator(three).Render(kFrame);
  EXPECT_TRUE(furrow::testing::SameImage(a.stereo.left, b.stereo.left));
  EXPECT_TRUE(furrow::testing::SameImage(a.stereo.right, b.stereo.right));
  const SimFrame ideal = Simulator(Config(Ideal())).Render(kFrame);
  EXPECT_FALSE(furrow::testing::SameImage(a.stereo.left, ideal.stereo.left));
  EXPECT_FALSE(furrow::testing::SameImage(a.stereo.right, ideal.stereo.right));
}

TEST(SensorModel, BadValuesAreRejectedByKey) {
  for (const Field<SensorModel>& f : SensorModelFields()) {
    SimConfig c = Config(SensorModel{});
    f.set(c.sensor, f.spec.range.hi + 1.0);
    try {
      Validate(c);
      ADD_FAILURE() << f.spec.key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.location(), f.spec.key);
    }
  }
}

}  // namespace
}  // namespace furrow::sim

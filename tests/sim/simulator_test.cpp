// The simulator's contract: configuration checks, camera, timing, and determinism (the same
// seed gives byte-identical images whatever the thread count; another seed differs).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <thread>
#include <vector>

#include "furrow/core/errors.hpp"
#include "furrow/sim/simulator.hpp"
#include "sim_fixture.hpp"
#include "support/images.hpp"

namespace furrow::sim {
namespace {

SimConfig Short(std::uint64_t seed = 1, int threads = 0) {
  SimConfig c;
  c.sensor = PresetModel(SensorPreset::kIdeal);
  c.seed = seed;
  c.scale = 0.5;
  c.duration_s = 2.0;
  c.threads = threads;
  return c;
}

TEST(SimConfig, RejectsOutOfRangeValues) {
  const auto rejects = [](auto edit, const std::string& key) {
    SimConfig c;
    edit(c);
    try {
      Validate(c);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.location(), key);
    }
  };
  rejects([](SimConfig& c) { c.scale = -1.0; }, "scale");
  rejects([](SimConfig& c) { c.scale = 0.0; }, "scale");
  rejects([](SimConfig& c) { c.duration_s = 0.0; }, "duration_s");
  rejects([](SimConfig& c) { c.rate_hz = -10.0; }, "rate_hz");
  rejects([](SimConfig& c) { c.sensor.noise_sigma = -1.0; }, "noise_sigma");
  rejects([](SimConfig& c) { c.sensor.exposure_jitter = 2.0; }, "exposure_jitter");
  rejects([](SimConfig& c) { c.sensor.vignetting = 0.95; }, "vignetting");
  rejects([](SimConfig& c) { c.sensor.right_gain = 0.0; }, "right_gain");
  rejects([](SimConfig& c) { c.sensor.right_dy_px = std::nan(""); }, "right_dy_px");
  rejects([](SimConfig& c) { c.sensor.exposure_ms = 20.0, c.rate_hz = 100.0; }, "exposure_ms");
  rejects([](SimConfig& c) { c.threads = -1; }, "threads");
  EXPECT_NO_THROW(Validate(SimConfig{}));
  SimConfig bad;
  bad.scale = -0.5;
  EXPECT_THROW(Simulator{bad}, InputError);
}

TEST(SimConfig, ParsesScenarioNames) {
  for (Scenario s : {Scenario::kField, Scenario::kOrchard, Scenario::kDistinctive}) {
    EXPECT_EQ(EnumFromName(kScenarioNames, ScenarioName(s)), s);
  }
  EXPECT_EQ(ScenarioName(Scenario::kOrchard), "orchard");
  EXPECT_FALSE(EnumFromName(kScenarioNames, "vineyard").has_value());
}

TEST(Simulator, FieldSafeCameraScaledAndTenHertz) {
  const Simulator& sim = testing::Shared();
  const StereoCamera& cam = sim.Camera();
  EXPECT_EQ(cam.width, 512);
  EXPECT_EQ(cam.height, 272);
  EXPECT_DOUBLE_EQ(cam.fx, 580.64 * 0.5);
  EXPECT_DOUBLE_EQ(cam.baseline_m, 0.2096);
  EXPECT_TRUE(cam.Validate().empty());
  ASSERT_EQ(sim.size(), 1800u);  // 180 s at 10 Hz
  EXPECT_DOUBLE_EQ(sim.GroundTruth()[25].t_s, 2.5);
  const SimFrame f = sim.Render(7);
  EXPECT_EQ(f.stereo.index, 7u);
  EXPECT_DOUBLE_EQ(f.stereo.t_s, 0.7);
  EXPECT_EQ(f.stereo.left.type(), CV_8UC1);
  EXPECT_EQ(f.stereo.right.size(), f.stereo.left.size());
  EXPECT_EQ(f.depth.type(), CV_32FC1);
  EXPECT_EQ(f.surface.size(), f.stereo.left.size());
}

TEST(Simulator, CameraRidesAtMountHeightPitchedDown) {
  const Simulator& sim = testing::Shared();
  for (std::size_t i = 0; i < sim.size(); i += 97) {
    const Pose& T = sim.GroundTruth()[i].pose;
    EXPECT_NEAR(T.translation().z(), 1.6, 0.03) << "frame " << i;
    // Optical axis (camera z) below the horizon by the pitch, +- vibration.
    const double down = std::asin(-T.rotation().col(2).z()) * 180.0 / 3.14159265358979;
    EXPECT_NEAR(down, 8.0, 1.0) << "frame " << i;
  }
}

TEST(Simulator, TractorSpeedsBetweenOneAndAHalfAndThreeMetresPerSecond) {
  const Trajectory& gt = testing::Shared().GroundTruth();
  double lo = 1e9, hi = 0.0;
  for (std::size_t i = 10; i < gt.size(); i += 10) {
    const double v = (gt[i].pose.translation() - gt[i - 10].pose.translation()).norm() /
                     (gt[i].t_s - gt[i - 10].t_s);
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  std::cout << "[ sim ] speed over 1 s windows: " << lo << " .. " << hi << " m/s\n";
  EXPECT_GT(lo, 1.4);
  EXPECT_LT(hi, 3.1);
}

TEST(Determinism, SameSeedGivesByteIdenticalFramesAtAnyThreadCount) {
  const Simulator a(Short(1, 1)), b(Short(1, 2));
  for (std::size_t i : {0u, 13u}) {
    const SimFrame fa = a.Render(i), fb = b.Render(i);
    EXPECT_TRUE(furrow::testing::SameImage(fa.stereo.left, fb.stereo.left)) << "frame " << i;
    EXPECT_TRUE(furrow::testing::SameImage(fa.stereo.right, fb.stereo.right)) << "frame " << i;
    EXPECT_TRUE(furrow::testing::SameImage(fa.depth, fb.depth)) << "frame " << i;
    EXPECT_TRUE(furrow::testing::SameImage(fa.surface, fb.surface)) << "frame " << i;
    EXPECT_EQ(fa.T_w_c.Matrix4(), fb.T_w_c.Matrix4());
  }
  EXPECT_TRUE(furrow::testing::SameImage(a.TopDownMap(), b.TopDownMap()));
  EXPECT_EQ(a.Parameters(), b.Parameters());
}

TEST(Determinism, ConcurrentRenderCallsOnOneSimulatorAgree) {
  const Simulator sim(Short(1, 1));
  const SimFrame alone = sim.Render(6);
  std::vector<SimFrame> frames(3);
  std::vector<std::thread> callers;
  for (SimFrame& f : frames)
    callers.emplace_back([&sim, &f]() { f = sim.Render(6); });
  for (std::thread& t : callers)
    t.join();
  for (const SimFrame& f : frames) {
    EXPECT_TRUE(furrow::testing::SameImage(f.stereo.left, alone.stereo.left));
    EXPECT_TRUE(furrow::testing::SameImage(f.stereo.right, alone.stereo.right));
    EXPECT_TRUE(furrow::testing::SameImage(f.depth, alone.depth));
  }
}

TEST(Determinism, SensorNoiseAndExposureAreSeededToo) {
  SimConfig c = Short();
  c.sensor.noise_sigma = 2.0;
  c.sensor.exposure_jitter = 0.1;
  const Simulator a(c), b(c);
  const SimFrame fa = a.Render(3), fb = b.Render(3);
  EXPECT_TRUE(furrow::testing::SameImage(fa.stereo.left, fb.stereo.left));
  const SimFrame clean = Simulator(Short()).Render(3);
  EXPECT_FALSE(furrow::testing::SameImage(fa.stereo.left, clean.stereo.left));
  EXPECT_TRUE(
      furrow::testing::SameImage(fa.depth, clean.depth));  // the sensor does not move the world
}

TEST(Determinism, AnotherSeedGivesAnotherWorld) {
  const SimFrame a = Simulator(Short(1)).Render(5), b = Simulator(Short(2)).Render(5);
  EXPECT_FALSE(furrow::testing::SameImage(a.stereo.left, b.stereo.left));
  EXPECT_GT(cv::norm(a.stereo.left, b.stereo.left, cv::NORM_L1) / a.stereo.left.total(), 2.0);
}

TEST(Simulator, ParametersDescribeEverything) {
  const auto params = testing::Shared().Parameters();
  std::map<std::string, std::string> p(params.begin(), params.end());
  EXPECT_EQ(params.size(), p.size()) << "duplicate keys";
  EXPECT_EQ(p.at("sim.scenario"), "field");
  EXPECT_EQ(p.at("sim.seed"), "1");
  EXPECT_EQ(p.at("sim.scale"), "0.5");
  EXPECT_EQ(p.at("camera.fx"), "290.32");
  EXPECT_EQ(p.at("camera.frames"), "1800");
  EXPECT_EQ(p.at("sim.camera"), "ideal");
  for (const Field<SensorModel>& f : SensorModelFields())
    EXPECT_EQ(p.count("sim." + f.spec.key), 1u) << f.spec.key;
  EXPECT_EQ(p.at("sim.right_gain"), "1");
  for (const char* key : {"world.generator", "world.field_width_m", "world.row_period_m",
                          "world.sun_azimuth_deg", "world.objects", "path.lanes"}) {
    EXPECT_EQ(p.count(key), 1u) << key;
  }
}

TEST(Simulator, TopDownMapShowsThePath) {
  const cv::Mat map = testing::Shared().TopDownMap();
  ASSERT_EQ(map.type(), CV_8UC3);
  EXPECT_GT(map.cols, 500);
  int red = 0;
  for (int y = 0; y < map.rows; ++y) {
    for (int x = 0; x < map.cols; ++x) {
      const cv::Vec3b p = map.at<cv::Vec3b>(y, x);
      red += p[2] > 200 && p[1] < 60 && p[0] < 60;
    }
  }
  EXPECT_GT(red, 2000);
}

}  // namespace
}  // namespace furrow::sim

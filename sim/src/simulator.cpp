#include "furrow/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"
#include "path.hpp"
#include "renderer.hpp"
#include "world.hpp"

namespace furrow::sim {
namespace {

/// The FieldSAFE-like rectified stereo camera at scale 1.
StereoCamera FieldSafeCamera() {
  StereoCamera c;
  c.fx = c.fy = 580.64;
  c.cx = 511.5, c.cy = 271.5;
  c.baseline_m = 0.2096;
  c.width = 1024, c.height = 544;
  return c;
}

void Require(bool ok, const std::string& key, const std::string& reason) {
  if (!ok) throw InputError("sim config", key, reason);
}

/// Standard normal from a hash (Box-Muller on two 24-bit uniforms).
double Gaussian(std::uint32_t h) {
  const double u1 = (static_cast<double>(Unit(h)) + 1e-7) / (1.0 + 1e-7);
  const double u2 = static_cast<double>(Unit(Mix(h)));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// Sensor: gain, additive noise (approximately Gaussian: a sum of four hashed bytes), 8 bits.
cv::Mat Expose(const cv::Mat& radiance, float gain, float sigma, std::uint32_t seed) {
  cv::Mat out(radiance.size(), CV_8UC1);
  const float noise_scale = sigma / 147.8f;  // std. dev. of a sum of four uniform bytes
  for (int y = 0; y < radiance.rows; ++y) {
    const float* r = radiance.ptr<float>(y);
    std::uint8_t* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < radiance.cols; ++x) {
      float v = 255.0f * gain * r[x];
      if (sigma > 0.0f) {
        const std::uint32_t h = Hash(seed, x, y);
        const int sum =
            static_cast<int>((h & 255u) + ((h >> 8) & 255u) + ((h >> 16) & 255u) + (h >> 24));
        v += noise_scale * static_cast<float>(sum - 510);
      }
      o[x] = static_cast<std::uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
    }
  }
  return out;
}

}  // namespace

cv::Mat RenderTopDownMap(const World& world, const Trajectory& path);
std::vector<std::pair<std::string, std::string>> DescribeWorld(const World& world,
                                                               const PathPlan& plan);

struct Simulator::Impl {
  explicit Impl(const SimConfig& c)
      : config(c),
        camera(FieldSafeCamera().Scaled(c.scale)),
        world(BuildWorld(c)),
        plan(ScenarioPlan(c.scenario)),
        ground_truth(BuildTrajectory(world, plan, c)),
        renderer(world, camera,
                 c.threads > 0
                     ? c.threads
                     : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))) {}

  SimConfig config;
  StereoCamera camera;
  World world;
  PathPlan plan;
  Trajectory ground_truth;
  Renderer renderer;
  /// Reused by one Render call at a time; concurrent calls use their own.
  std::mutex buffers_mutex;
  RenderBuffers buffers;
};

std::string ScenarioName(Scenario scenario) {
  return NameOf(kScenarioNames, scenario);
}

void Validate(const SimConfig& c) {
  Require(c.scale > 0.0 && c.scale <= 4.0, "scale", "must be in (0, 4]");
  Require(std::lround(544.0 * c.scale) >= 16, "scale", "images would be smaller than 16 rows");
  Require(c.duration_s > 0.0 && c.duration_s <= 86400.0, "duration_s", "must be in (0, 86400]");
  Require(c.rate_hz > 0.0 && c.rate_hz <= 1000.0, "rate_hz", "must be in (0, 1000]");
  Require(c.noise_sigma >= 0.0 && c.noise_sigma <= 64.0, "noise_sigma", "must be in [0, 64]");
  Require(c.exposure_jitter >= 0.0 && c.exposure_jitter <= 1.0, "exposure_jitter",
          "must be in [0, 1]");
  Require(c.camera_height_m >= 0.3 && c.camera_height_m <= 10.0, "camera_height_m",
          "must be in [0.3, 10]");
  Require(c.camera_pitch_deg >= -20.0 && c.camera_pitch_deg <= 45.0, "camera_pitch_deg",
          "must be in [-20, 45]");
  Require(c.blackout_start_s >= 0.0 && std::isfinite(c.blackout_start_s), "blackout_start_s",
          "must be >= 0");
  Require(c.blackout_duration_s >= 0.0 && std::isfinite(c.blackout_duration_s),
          "blackout_duration_s", "must be >= 0");
  Require(c.threads >= 0, "threads", "must be >= 0");
}

Simulator::Simulator(const SimConfig& config) {
  Validate(config);
  impl_ = std::make_unique<Impl>(config);
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

std::size_t Simulator::size() const {
  return impl_->ground_truth.size();
}
const Trajectory& Simulator::GroundTruth() const {
  return impl_->ground_truth;
}
const StereoCamera& Simulator::Camera() const {
  return impl_->camera;
}
const SimConfig& Simulator::config() const {
  return impl_->config;
}

SimFrame Simulator::Render(std::size_t index) const {
  FURROW_CHECK(index < size(), "frame index out of range");
  const Impl& m = *impl_;
  SimFrame f;
  f.T_w_c = m.ground_truth[index].pose;
  f.stereo.index = index;
  f.stereo.t_s = m.ground_truth[index].t_s;
  const Pose T_c_r(Eigen::Quaterniond::Identity(), Eigen::Vector3d(m.camera.baseline_m, 0, 0));
  const auto i = static_cast<std::int32_t>(index);
  const auto gain = static_cast<float>(
      std::exp(m.config.exposure_jitter * Gaussian(Hash(m.world.seed, i, 0x6a17))));
  const auto sigma = static_cast<float>(m.config.noise_sigma);
  std::unique_lock<std::mutex> lock(impl_->buffers_mutex, std::try_to_lock);
  RenderBuffers own;
  RenderBuffers* b = lock.owns_lock() ? &impl_->buffers : &own;
  m.renderer.Render(f.T_w_c, b, &f.depth, &f.surface);
  f.stereo.left = Expose(b->radiance, gain, sigma, Hash(m.world.seed, i, 0x4c));
  m.renderer.Render(f.T_w_c * T_c_r, b, nullptr, nullptr);
  f.stereo.right = Expose(b->radiance, gain, sigma, Hash(m.world.seed, i, 0x52));
  const double t = f.stereo.t_s;
  if (t >= m.config.blackout_start_s &&
      t < m.config.blackout_start_s + m.config.blackout_duration_s) {
    f.stereo.left.setTo(0);
    f.stereo.right.setTo(0);
  }
  return f;
}

cv::Mat Simulator::TopDownMap() const {
  return RenderTopDownMap(impl_->world, impl_->ground_truth);
}

std::vector<std::pair<std::string, std::string>> Simulator::Parameters() const {
  const Impl& m = *impl_;
  auto num = [](double v) {  // the fewest significant digits, at least 6, that read back as v
    std::string text;
    for (int digits = 6; digits <= 17; ++digits) {
      text = General(v, digits);
      if (std::strtod(text.c_str(), nullptr) == v) break;
    }
    return text;
  };
  const SimConfig& c = m.config;
  std::vector<std::pair<std::string, std::string>> p = {
      {"sim.scenario", ScenarioName(c.scenario)},
      {"sim.seed", std::to_string(c.seed)},
      {"sim.scale", num(c.scale)},
      {"sim.duration_s", num(c.duration_s)},
      {"sim.rate_hz", num(c.rate_hz)},
      {"sim.noise_sigma", num(c.noise_sigma)},
      {"sim.exposure_jitter", num(c.exposure_jitter)},
      {"sim.camera_height_m", num(c.camera_height_m)},
      {"sim.camera_pitch_deg", num(c.camera_pitch_deg)},
      {"sim.blackout_start_s", num(c.blackout_start_s)},
      {"sim.blackout_duration_s", num(c.blackout_duration_s)},
      {"camera.width", std::to_string(m.camera.width)},
      {"camera.height", std::to_string(m.camera.height)},
      {"camera.fx", num(m.camera.fx)},
      {"camera.fy", num(m.camera.fy)},
      {"camera.cx", num(m.camera.cx)},
      {"camera.cy", num(m.camera.cy)},
      {"camera.baseline_m", num(m.camera.baseline_m)},
      {"camera.frames", std::to_string(size())},
  };
  for (auto& kv : DescribeWorld(m.world, m.plan))
    p.push_back(std::move(kv));
  return p;
}

}  // namespace furrow::sim

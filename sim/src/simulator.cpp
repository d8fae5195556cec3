#include "furrow/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>

#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"
#include "path.hpp"
#include "renderer.hpp"
#include "sensor.hpp"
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

/// The camera the right image is really rendered with: the nominal one off by the model's
/// rectification residual (principal point lower, focal length scaled).
StereoCamera RightCamera(const StereoCamera& nominal, const SensorModel& m, double scale) {
  StereoCamera c = nominal;
  c.cy += m.right_dy_px * scale;
  c.fx *= 1.0 + m.right_focal_mismatch;
  c.fy *= 1.0 + m.right_focal_mismatch;
  return c;
}

bool HasRectificationResidual(const SensorModel& m) {
  return m.right_dy_px != 0.0 || m.right_roll_deg != 0.0 || m.right_focal_mismatch != 0.0;
}

/// T_c_r of the real right camera: the baseline, then the residual roll about its optical axis.
Pose RightFromLeft(const StereoCamera& nominal, const SensorModel& m) {
  const Pose T_c_r(Eigen::Quaterniond::Identity(), Eigen::Vector3d(nominal.baseline_m, 0, 0));
  if (m.right_roll_deg == 0.0) return T_c_r;
  const double roll = m.right_roll_deg * 3.141592653589793 / 180.0;
  return T_c_r * Pose(Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ())),
                      Eigen::Vector3d::Zero());
}

int ThreadCount(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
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
        threads(ThreadCount(c.threads)),
        renderer(world, camera, threads),
        right_camera(RightCamera(camera, c.sensor, c.scale)),
        T_c_r(RightFromLeft(camera, c.sensor)) {
    if (HasRectificationResidual(c.sensor)) right_renderer.emplace(world, right_camera, threads);
  }

  const Renderer& Right() const { return right_renderer ? *right_renderer : renderer; }
  /// One camera's image: radiance of the pose, motion blur, exposure.
  cv::Mat Shoot(const Renderer& r, const StereoCamera& cam, const Pose& T_w_x, const Pose& T_c_x,
                std::size_t index, const ExposureSettings& exposure, RenderBuffers* b,
                cv::Mat* depth, cv::Mat* surface) const;

  SimConfig config;
  StereoCamera camera;
  World world;
  PathPlan plan;
  Trajectory ground_truth;
  int threads;
  Renderer renderer;
  StereoCamera right_camera;               ///< the real right camera (calib.yaml: `camera`)
  Pose T_c_r;                              ///< the real right camera in the left camera
  std::optional<Renderer> right_renderer;  ///< with right_camera; none without a residual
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
  Require(std::llround(c.duration_s * c.rate_hz) >= 2, "duration_s",
          "must give at least 2 frames (" + General(2.0 / c.rate_hz, 6) + " s at " +
              General(c.rate_hz, 6) + " Hz)");
  Require(c.camera_height_m >= 0.3 && c.camera_height_m <= 10.0, "camera_height_m",
          "must be in [0.3, 10]");
  Require(c.camera_pitch_deg >= -20.0 && c.camera_pitch_deg <= 45.0, "camera_pitch_deg",
          "must be in [-20, 45]");
  Require(c.blackout_start_s >= 0.0 && std::isfinite(c.blackout_start_s), "blackout_start_s",
          "must be >= 0");
  Require(c.blackout_duration_s >= 0.0 && std::isfinite(c.blackout_duration_s),
          "blackout_duration_s", "must be >= 0");
  Require(c.threads >= 0, "threads", "must be >= 0");
  for (const Field<SensorModel>& f : SensorModelFields()) {
    const double v = std::get<double>(f.get(c.sensor));
    Require(std::isfinite(v) && f.spec.range.Contains(v), f.spec.key,
            "must be in " + f.spec.range.ToString());
  }
  Require(c.sensor.exposure_ms <= 1000.0 / c.rate_hz, "exposure_ms",
          "must not exceed the frame interval (" + General(1000.0 / c.rate_hz, 6) + " ms)");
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

cv::Mat Simulator::Impl::Shoot(const Renderer& r, const StereoCamera& cam, const Pose& T_w_x,
                               const Pose& T_c_x, std::size_t index,
                               const ExposureSettings& exposure, RenderBuffers* b, cv::Mat* depth,
                               cv::Mat* surface) const {
  const double exposure_s = 1e-3 * config.sensor.exposure_ms;
  if (exposure_s <= 0.0) {
    r.Render(T_w_x, b, depth, surface);
    return Expose(b->radiance, exposure, threads);
  }
  cv::Mat own_depth, blurred;
  cv::Mat* z = depth ? depth : &own_depth;
  r.Render(T_w_x, b, z, surface);
  // The left camera's start and end poses relative to the middle, carried to camera x.
  const auto [T_s_c, T_e_c] = ExposureEnds(ground_truth, index, exposure_s);
  const Pose T_x_c = T_c_x.Inverse();
  MotionBlur(b->radiance, *z, cam, T_x_c * T_s_c * T_c_x, T_x_c * T_e_c * T_c_x, threads, &blurred);
  return Expose(blurred, exposure, threads);
}

SimFrame Simulator::Render(std::size_t index) const {
  FURROW_CHECK(index < size(), "frame index out of range");
  const Impl& m = *impl_;
  const SensorModel& sensor = m.config.sensor;
  SimFrame f;
  f.T_w_c = m.ground_truth[index].pose;
  f.stereo.index = index;
  f.stereo.t_s = m.ground_truth[index].t_s;
  const auto i = static_cast<std::int32_t>(index);
  const std::uint32_t seed = m.world.seed;
  const double log_gain = sensor.exposure_jitter * Gaussian(Hash(seed, i, 0x6a17)) +
                          ExposureDrift(sensor, seed, f.stereo.t_s);
  const double gain = std::exp(log_gain);
  ExposureSettings left;
  left.gain = static_cast<float>(gain);
  left.noise_sigma = static_cast<float>(sensor.noise_sigma);
  left.shot_noise_gain = static_cast<float>(sensor.shot_noise_gain);
  left.vignetting = static_cast<float>(sensor.vignetting);
  left.seed = Hash(seed, i, 0x4c);
  ExposureSettings right = left;
  right.gain =
      static_cast<float>(gain * sensor.right_gain *
                         std::exp(sensor.right_gain_jitter * Gaussian(Hash(seed, i, 0x726a))));
  right.seed = Hash(seed, i, 0x52);
  std::unique_lock<std::mutex> lock(impl_->buffers_mutex, std::try_to_lock);
  RenderBuffers own;
  RenderBuffers* b = lock.owns_lock() ? &impl_->buffers : &own;
  f.stereo.left =
      m.Shoot(m.renderer, m.camera, f.T_w_c, Pose(), index, left, b, &f.depth, &f.surface);
  f.stereo.right = m.Shoot(m.Right(), m.right_camera, f.T_w_c * m.T_c_r, m.T_c_r, index, right, b,
                           nullptr, nullptr);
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
      {"sim.camera", NameOf(kSensorPresetNames, NearestPreset(c.sensor))},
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
  auto at =
      std::find_if(p.begin(), p.end(), [](const auto& kv) { return kv.first == "sim.camera"; });
  for (const Field<SensorModel>& f : SensorModelFields())
    at = p.insert(at + 1, {"sim." + f.spec.key, num(std::get<double>(f.get(c.sensor)))});
  for (auto& kv : DescribeWorld(m.world, m.plan))
    p.push_back(std::move(kv));
  return p;
}

}  // namespace furrow::sim

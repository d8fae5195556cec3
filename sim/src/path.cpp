#include "path.hpp"

#include <algorithm>
#include <cmath>

#include "furrow/core/angles.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::sim {
namespace {

constexpr double kStep = 0.05;  // path sampling, metres

double Deg(double d) {
  return d * kPi / 180.0;
}

/// Smooth 1D value noise in [-1, 1] with unit knot spacing.
double Noise1(std::uint32_t seed, double t) {
  const double f = std::floor(t);
  const int i = static_cast<int>(f);
  const double a = 2.0 * static_cast<double>(Unit(Hash(seed, i))) - 1.0;
  const double b = 2.0 * static_cast<double>(Unit(Hash(seed, i + 1))) - 1.0;
  const double s = t - f;
  return a + (b - a) * s * s * (3.0 - 2.0 * s);
}

struct PathSample {
  double x, y, heading, speed;  // heading unwrapped, radians from +x
};

/// Appends straight and circular pieces to a path sampled every kStep metres.
class PathBuilder {
 public:
  PathBuilder(double x, double y, double heading) : x_(x), y_(y), heading_(heading) {
    samples_.push_back({x, y, heading, 0.0});
  }
  void Straight(double length, double speed) { Piece(length, 0.0, speed); }
  void Arc(double radius, double angle, double speed) {
    Piece(radius * std::abs(angle), angle > 0 ? 1.0 / radius : -1.0 / radius, speed);
  }
  double x() const { return x_; }
  double y() const { return y_; }
  double time() const { return time_; }
  std::vector<PathSample>& samples() { return samples_; }

 private:
  void Piece(double length, double curvature, double speed) {
    const int n = std::max(1, static_cast<int>(std::ceil(length / kStep)));
    const double ds = length / n;
    samples_.back().speed = speed;
    for (int i = 0; i < n; ++i) {
      const double h1 = heading_ + curvature * ds;
      if (curvature == 0.0) {
        x_ += ds * std::cos(heading_), y_ += ds * std::sin(heading_);
      } else {
        x_ += (std::sin(h1) - std::sin(heading_)) / curvature;
        y_ -= (std::cos(h1) - std::cos(heading_)) / curvature;
      }
      heading_ = h1;
      samples_.push_back({x_, y_, heading_, speed});
    }
    time_ += length / speed;
  }

  double x_, y_, heading_, time_ = 0.0;
  std::vector<PathSample> samples_;
};

/// Lanes and headland turns until the path lasts longer than `duration_s`.
std::vector<PathSample> LayOut(const World& world, const PathPlan& plan, double duration_s) {
  const double length = world.layout.length_m, r = plan.turn_radius_m;
  const double over = plan.overrun_m;
  const auto lane = [&](std::size_t pass) {
    return static_cast<double>(
        world.lane_x.at(static_cast<std::size_t>(plan.lanes[pass % plan.lanes.size()])));
  };
  // Every other turn at a headland reaches deeper into it, as drivers do not repeat a turn.
  const auto overrun = [&](std::size_t pass) { return (pass / 2) % 2 == 0 ? over : over + 2.5; };
  PathBuilder b(lane(0), -over, kPi / 2);
  for (std::size_t pass = 0;; ++pass) {
    const bool north = pass % 2 == 0;
    const double jitter = Unit(Hash(world.seed, 71, static_cast<int>(pass)));
    const double speed = static_cast<double>(plan.pass_speed_mps) + 0.2 * (2.0 * jitter - 1.0);
    b.Straight(std::abs((north ? length + overrun(pass) : -overrun(pass)) - b.y()), speed);
    if (b.time() > duration_s + 2.0) break;
    const double dx = lane(pass + 1) - lane(pass);
    FURROW_CHECK(std::abs(dx) >= 2.0 * r - 1e-6, "consecutive lanes closer than a turn diameter");
    const double turn = (north ? -1.0 : 1.0) * (dx > 0 ? 1.0 : -1.0) * kPi / 2;
    b.Arc(r, turn, plan.turn_speed_mps);
    b.Straight(std::abs(dx) - 2.0 * r, plan.turn_speed_mps);
    b.Arc(r, turn, plan.turn_speed_mps);
  }
  return std::move(b.samples());
}

/// Moving average of the target speeds over +-4 m, applied twice (smooth accelerations).
void SmoothSpeeds(std::vector<PathSample>* path) {
  const int half = static_cast<int>(4.0 / kStep), n = static_cast<int>(path->size());
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> prefix(path->size() + 1, 0.0);
    for (int i = 0; i < n; ++i)
      prefix[i + 1] = prefix[i] + (*path)[i].speed;
    for (int i = 0; i < n; ++i) {
      const int a = std::max(0, i - half), b = std::min(n, i + half + 1);
      (*path)[i].speed = (prefix[b] - prefix[a]) / (b - a);
    }
  }
}

/// Vehicle (x forward, y left, z up) to world, with wander and vibration at time t.
Pose VehiclePose(std::uint32_t seed, const PathSample& s, double arc, double t) {
  const double wander = 0.12 * Noise1(seed ^ 0x77u, arc / 14.0);
  const double slope =
      0.12 * (Noise1(seed ^ 0x77u, (arc + 0.5) / 14.0) - Noise1(seed ^ 0x77u, (arc - 0.5) / 14.0));
  const double yaw = s.heading + std::atan(slope) + Deg(0.15) * Noise1(seed ^ 5u, t * 0.9);
  const double roll =
      Deg(0.35) * Noise1(seed ^ 1u, t * 1.7) + Deg(0.12) * Noise1(seed ^ 2u, t * 6.1);
  const double pitch =
      Deg(0.3) * Noise1(seed ^ 3u, t * 1.3) + Deg(0.1) * Noise1(seed ^ 4u, t * 5.3);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d p(s.x - wander * std::sin(s.heading), s.y + wander * std::cos(s.heading),
                          0.008 * Noise1(seed ^ 6u, t * 3.3));
  return Pose(R, p);
}

/// Left camera in the vehicle frame: `height` above the ground, pitched down by `pitch`.
Pose CameraMount(double height, double pitch) {
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(-std::sin(pitch), 0, -std::cos(pitch));
  R.col(2) = Eigen::Vector3d(std::cos(pitch), 0, -std::sin(pitch));
  return Pose(R, Eigen::Vector3d(0, 0, height));
}

}  // namespace

PathPlan ScenarioPlan(Scenario scenario) {
  PathPlan plan;
  if (scenario == Scenario::kOrchard) {
    plan.lanes = {0, 2, 4, 0, 4, 0, 2, 4, 1, 3};
  } else {
    plan.lanes = {0, 1, 0, 1, 2, 0, 2, 1, 0, 2};
  }
  return plan;
}

Trajectory BuildTrajectory(const World& world, const PathPlan& plan, const SimConfig& config) {
  std::vector<PathSample> path = LayOut(world, plan, config.duration_s);
  SmoothSpeeds(&path);
  std::vector<double> time(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double ds = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    time[i] = time[i - 1] + 2.0 * ds / (path[i].speed + path[i - 1].speed);
  }
  const Pose T_v_c = CameraMount(config.camera_height_m, Deg(config.camera_pitch_deg));
  const auto frames = static_cast<std::size_t>(std::llround(config.duration_s * config.rate_hz));
  Trajectory trajectory;
  trajectory.reserve(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / config.rate_hz;
    const auto it = std::upper_bound(time.begin(), time.end(), t);
    const std::size_t i =
        std::min<std::size_t>(std::max<std::ptrdiff_t>(it - time.begin(), 1), path.size() - 1);
    const double a = std::clamp((t - time[i - 1]) / (time[i] - time[i - 1]), 0.0, 1.0);
    PathSample s = path[i - 1];
    s.x += a * (path[i].x - s.x), s.y += a * (path[i].y - s.y);
    s.heading += a * (path[i].heading - s.heading);
    const double arc = kStep * (static_cast<double>(i - 1) + a);
    trajectory.push_back({t, VehiclePose(world.seed, s, arc, t) * T_v_c});
  }
  return trajectory;
}

}  // namespace furrow::sim

// Shared simulator instances for the sim tests: building a world costs ~0.1 s, so each test
// binary builds the default ones once. Tests use scale 0.5 and short runs to stay fast, and the
// ideal camera (exact images: a projected world point lands where it was drawn).
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "furrow/sim/simulator.hpp"

namespace furrow::sim::testing {

/// The default field (or another scenario) at scale 0.5 with the full default path, ideal camera.
inline const Simulator& Shared(Scenario scenario = Scenario::kField, double scale = 0.5) {
  static std::map<std::tuple<int, double>, std::unique_ptr<Simulator>> cache;
  auto& slot = cache[{static_cast<int>(scenario), scale}];
  if (!slot) {
    SimConfig config;
    config.sensor = PresetModel(SensorPreset::kIdeal);
    config.scenario = scenario;
    config.scale = scale;
    slot = std::make_unique<Simulator>(config);
  }
  return *slot;
}

/// Index of the first frame whose camera satisfies `pred(x, y)` (world metres), or -1.
template <class Pred>
int FindFrame(const Simulator& sim, Pred pred, std::size_t from = 0) {
  for (std::size_t i = from; i < sim.size(); ++i) {
    const Eigen::Vector3d& t = sim.GroundTruth()[i].pose.translation();
    if (pred(t.x(), t.y())) return static_cast<int>(i);
  }
  return -1;
}

/// A numeric entry of Simulator::Parameters() ("world.field_length_m", ...).
inline double Param(const Simulator& sim, const std::string& key) {
  for (const auto& [k, v] : sim.Parameters()) {
    if (k == key) return std::stod(v);
  }
  return std::nan("");
}

/// Heading of the camera's optical axis in the horizontal plane, radians from +x.
inline double Heading(const Pose& T_w_c) {
  const Eigen::Vector3d z = T_w_c.rotation().col(2);
  return std::atan2(z.y(), z.x());
}

}  // namespace furrow::sim::testing

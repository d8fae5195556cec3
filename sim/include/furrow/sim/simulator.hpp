// furrow::sim: a synthetic agricultural field seen by a rectified stereo camera on a tractor.
// Input: a SimConfig (scenario, seed, image scale, camera model). Output, in memory only:
// 8-bit stereo pairs with the left depth image, and the exact ground truth T_w_c of the left
// camera (x right, y down, z forward) at the middle of each exposure. World: x east, y north,
// z up, ground plane z = 0. A ray caster shades world-coordinate textures; the camera model
// (sensor_model.hpp: noise, exposure, vignetting, motion blur, a rectification residual of the
// right camera) acts on its radiance. With the ideal model, projecting a world point with the
// ground truth lands where it was drawn. Results are a pure function of the config (any thread
// count).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/core/frame.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/sim/sensor_model.hpp"

namespace furrow::sim {

/// field: aliased crop rows; orchard: tree rows, revisits in the opposite direction;
/// distinctive: the field's path in a non-repetitive world (a control).
enum class Scenario { kField, kOrchard, kDistinctive };
/// The scenarios' names in world.yaml and on the command line (--scenario).
inline constexpr EnumName<Scenario> kScenarioNames[] = {{Scenario::kField, "field"},
                                                        {Scenario::kOrchard, "orchard"},
                                                        {Scenario::kDistinctive, "distinctive"}};
std::string ScenarioName(Scenario scenario);  ///< its name in kScenarioNames

struct SimConfig {
  Scenario scenario = Scenario::kField;  ///< world and path preset
  std::uint64_t seed = 1;                ///< textures, object layout, path and sensor noise
  double scale = 1.0;                    ///< image scale: 1 = 1024x544 (FieldSAFE), 0.5 = 512x272
  double duration_s = 180.0;             ///< length of the run, seconds
  double rate_hz = 10.0;                 ///< frame rate, Hz
  double camera_height_m = 1.6;          ///< left camera above the ground, metres
  double camera_pitch_deg = 8.0;         ///< camera pitched down from horizontal, degrees
  double blackout_start_s = 0.0;         ///< frames with blackout_start_s <= t_s <
  double blackout_duration_s = 0.0;      ///< start + duration are black (a covered lens); 0: none
  int threads = 0;                       ///< render threads, 0 = all hardware threads
  SensorModel sensor;                    ///< camera model; default: the realistic preset
};

/// Throws InputError (file "sim config", key = field name, a sensor key bare) for out-of-range
/// values.
void Validate(const SimConfig& config);

struct SimFrame {
  StereoFrame stereo;  ///< index, t_s and the CV_8UC1 left/right images
  cv::Mat depth;       ///< CV_32FC1, Z of the surface seen by each left pixel, metres; 0 = sky
  cv::Mat surface;     ///< CV_8UC1 per left pixel: 0 sky, 1 ground, 2 object
  Pose T_w_c;          ///< ground truth of the left camera
};

class Simulator {
 public:
  /// Validates the config, builds the world and the path. Throws InputError on a bad config.
  explicit Simulator(const SimConfig& config);
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  std::size_t size() const;  ///< number of frames
  SimFrame Render(std::size_t index) const;
  const Trajectory& GroundTruth() const;  ///< T_w_c of the left camera at every frame
  /// The nominal (ideal) calibration, as calib.yaml holds it; the right image comes from a
  /// camera off it by the model's rectification residual.
  const StereoCamera& Camera() const;
  const SimConfig& config() const;
  /// Top-down view of the world with the path (red) and start (green), BGR, north up.
  cv::Mat TopDownMap() const;
  /// Every parameter of the world and camera as ordered ("section.key", value) pairs.
  std::vector<std::pair<std::string, std::string>> Parameters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct RevisitStats {
  int events = 0;              ///< connected stretches re-covering an earlier stretch
  int same_direction = 0;      ///< of which driven the same way
  int opposite_direction = 0;  ///< of which driven the opposite way
};

/// Revisits in a trajectory: pairs of poses where the later revisits the earlier the same or the
/// opposite way (furrow::ClassifyRevisit with these criteria, distance in the horizontal plane),
/// grouped into connected stretches (a stretch covered k times before counts k times). Stretches
/// shorter than 1 s are ignored.
RevisitStats CountRevisits(const Trajectory& T_w_c, double radius_m = 2.0, double min_gap_s = 20.0,
                           double max_angle_deg = 30.0);

}  // namespace furrow::sim

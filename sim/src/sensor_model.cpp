#include "furrow/sim/sensor_model.hpp"

#include <variant>

namespace furrow::sim {

SensorModel PresetModel(SensorPreset preset) {
  if (preset == SensorPreset::kRealistic) return SensorModel{};
  SensorModel m;
  m.noise_sigma = 0.0;
  m.shot_noise_gain = 0.0;
  m.exposure_drift = 0.0;
  m.exposure_jitter = 0.0;
  m.right_gain = 1.0;
  m.right_gain_jitter = 0.0;
  m.vignetting = 0.0;
  m.exposure_ms = 0.0;
  m.right_dy_px = 0.0;
  m.right_roll_deg = 0.0;
  m.right_focal_mismatch = 0.0;
  return m;
}

SensorPreset NearestPreset(const SensorModel& model) {
  auto differences = [&](SensorPreset preset) {
    const SensorModel p = PresetModel(preset);
    int n = 0;
    for (const Field<SensorModel>& f : SensorModelFields())
      n += f.get(model) != f.get(p);
    return n;
  };
  return differences(SensorPreset::kIdeal) < differences(SensorPreset::kRealistic)
             ? SensorPreset::kIdeal
             : SensorPreset::kRealistic;
}

std::vector<Field<SensorModel>> SensorModelFields() {
  using S = SensorModel;
  return {
      NumberField("noise_sigma", &S::noise_sigma, "gray levels", Range::Closed(0, 64),
                  "read noise: sigma of the additive noise"),
      NumberField("shot_noise_gain", &S::shot_noise_gain, "gray levels/e-", Range::Closed(0, 4),
                  "conversion gain: shot-noise variance = gain * signal"),
      NumberField("exposure_drift", &S::exposure_drift, "-", Range::Closed(0, 1),
                  "amplitude of the smooth log-gain drift of the auto-exposure"),
      NumberField("exposure_drift_period_s", &S::exposure_drift_period_s, "s",
                  Range::Closed(0.1, 3600), "period of the drift's slowest component"),
      NumberField("exposure_jitter", &S::exposure_jitter, "-", Range::Closed(0, 1),
                  "std. dev. of an independent per-frame log gain"),
      NumberField("right_gain", &S::right_gain, "-", Range::Closed(0.5, 2),
                  "gain of the right camera relative to the left"),
      NumberField("right_gain_jitter", &S::right_gain_jitter, "-", Range::Closed(0, 0.5),
                  "std. dev. of the per-frame log of the right/left gain ratio"),
      NumberField("vignetting", &S::vignetting, "-", Range::Closed(0, 0.9),
                  "brightness lost at the image corners (1 - k r^2)"),
      NumberField("exposure_ms", &S::exposure_ms, "ms", Range::Closed(0, 50),
                  "exposure time: motion blur over [t - T/2, t + T/2]"),
      NumberField("right_dy_px", &S::right_dy_px, "px", Range::Closed(-5, 5),
                  "right principal point lower by this, pixels at scale 1"),
      NumberField("right_roll_deg", &S::right_roll_deg, "deg", Range::Closed(-2, 2),
                  "right camera rolled about its optical axis"),
      NumberField("right_focal_mismatch", &S::right_focal_mismatch, "-", Range::Closed(-0.01, 0.01),
                  "right focal length (1 + this) times the nominal"),
  };
}

}  // namespace furrow::sim

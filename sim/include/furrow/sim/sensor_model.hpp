// furrow::sim's camera model: what a real stereo rig adds to the renderer's exact radiance.
// Effects, in the order they act: motion blur over the exposure, vignetting, exposure gain (a
// smooth auto-exposure drift, per-frame jitter, a left/right gain mismatch), shot and read noise,
// 8-bit quantisation; and a rectification residual of the right camera (the right image is
// rendered by a slightly different camera than the one calib.yaml describes). Ground truth stays
// exact: T_w_c is the left camera at the middle of the exposure.
#pragma once

#include <vector>

#include "furrow/core/config_fields.hpp"
#include "furrow/core/enum_names.hpp"

namespace furrow::sim {

/// The inline defaults are the realistic preset: sizes of a machine-vision stereo rig such as
/// FieldSAFE's (global shutter, ~6500 e- full well, f/2-ish lens, outdoor auto-exposure),
/// calibrated once and then driven over rough ground for a season. Sources of the figures:
/// - noise: EMVA 1288 sheets of 1/3"-1/2" global-shutter CMOS (read noise 1.5-2.5 DN at 8 bits;
///   conversion gain 0.04 DN/e- gives sigma = sqrt(2^2 + 0.04 * 128) = 3.0 DN at mid-gray);
/// - exposure: outdoor auto-exposure settles the gain within +-10-20 % as clouds and the sun
///   angle change over tens of seconds; two free-running cameras differ by a few percent;
/// - vignetting: 20-30 % corner falloff is typical of 4-6 mm lenses wide open;
/// - exposure time: 4-8 ms in daylight at this frame rate;
/// - rectification: vertical disparity residuals of 0.2-0.3 px and roll of a few hundredths of
///   a degree appear when a rig's calibration is months old (KITTI's and EuRoC's raw pairs show
///   similar residuals); a focal mismatch of 3e-4 is 0.2 px at the image border.
struct SensorModel {
  double noise_sigma = 2.0;       ///< read noise: sigma of the additive noise, gray levels
  double shot_noise_gain = 0.04;  ///< conversion gain, gray levels per electron: the shot-noise
                                  ///< variance is this times the signal (gray levels^2); 0: none
  double exposure_drift = 0.15;   ///< amplitude of the smooth auto-exposure gain drift (0.15:
                                  ///< the gain wanders within about +-15 %)
  double exposure_drift_period_s = 40.0;  ///< period of the drift's slowest component, seconds
  double exposure_jitter = 0.0;     ///< std. dev. of an independent per-frame log gain (0.05 ~ 5 %)
  double right_gain = 0.95;         ///< gain of the right camera relative to the left
  double right_gain_jitter = 0.01;  ///< std. dev. of the per-frame log of that ratio
  double vignetting = 0.25;         ///< brightness lost at the image corners (1 - k r^2, r = 1
                                    ///< at a corner)
  double exposure_ms = 6.0;         ///< exposure time, ms: motion blur over [t - T/2, t + T/2]
  double right_dy_px = 0.25;        ///< rectification residual: the right principal point this
                                    ///< much lower, pixels at scale 1 (scaled with the image)
  double right_roll_deg = 0.02;     ///< ... the right camera rolled about its optical axis, deg
  double right_focal_mismatch = 3e-4;  ///< ... its focal length (1 + this) times the nominal
};

/// realistic: SensorModel's defaults; ideal: exact images (no noise, blur, vignetting, drift or
/// residual), for tests that need them.
enum class SensorPreset { kRealistic, kIdeal };
inline constexpr EnumName<SensorPreset> kSensorPresetNames[] = {
    {SensorPreset::kRealistic, "realistic"}, {SensorPreset::kIdeal, "ideal"}};

SensorModel PresetModel(SensorPreset preset);
/// The preset `model` differs from in the fewest keys (realistic on a tie).
SensorPreset NearestPreset(const SensorModel& model);

/// Every field: key (the member's name), unit, valid range, doc. The keys of --sensor KEY=VALUE
/// and of world.yaml's sim: section.
std::vector<Field<SensorModel>> SensorModelFields();

}  // namespace furrow::sim

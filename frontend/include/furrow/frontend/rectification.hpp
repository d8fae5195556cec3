// Calibration health of a rectified stereo pair, measured and corrected online (issue 17).
//
// A rig's rectification is never exact, and it drifts with vibration and temperature: the right
// image keeps a residual that, to first order, is a vertical offset, a roll about the principal
// point c and a focal mismatch,
//   p_actual = c + diag(1 + scale_columns, 1 + scale) Rot(roll) (p_ideal - c) + (0, dy_px).
// Sub-pixel residuals bias the disparities (a vertical offset moves the match along every slanted
// edge, a roll adds -roll (v - cy) to the disparity), and the odometry inherits it. A horizontal
// focal mismatch leaves no trace in vertical disparities (it looks like a depth error), so it is
// not estimated, and by default not corrected: applying the vertical scale to the columns too,
// as if the mismatch were isotropic (config correct_columns), took the KITTI raw drive's
// odometry from 0.75 % to 1.37 % drift, while a simulated rig with a truly isotropic mismatch of
// 8e-4 needs it (1.2 % without, 0.1 % with).
//
// Measurement: on keyframes, stereo matches are aligned from left to right with a 2D translation
// (Lucas-Kanade, corner-like patches only: the along-edge position of an edge is undetermined),
// giving the vertical disparity v_right - v_left of each. To first order it is
//   dv = dy_px + roll (u_right - cx) + scale (v_left - cy),
// which a robust (Huber) least-squares fit over a window of keyframes solves for the three
// parameters, with their standard errors. The fit runs on measurements mapped back to the
// original right image, so the estimate is of the total residual whatever correction was applied
// when they were taken.
//
// Correction: once the estimate is significant (displacement above apply_px somewhere in the
// image, and several standard errors from zero), every right image is resampled through the
// estimated map before feature extraction, so that matching, disparities and the loop
// detector's features all see a rectified pair; the measurement then sees only what is left,
// and the estimate converges to the residual itself (measured around zero, where sub-pixel
// alignment has no bias). On a perfectly rectified pair the estimate stays below the threshold
// and nothing changes.
#pragma once

#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "furrow/core/stereo_camera.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/frontend/features.hpp"

namespace furrow::frontend {

/// The right image's residual (model above).
struct RectificationResidual {
  double dy_px = 0.0;     ///< vertical offset of the right image, pixels (> 0: content lower)
  double roll_rad = 0.0;  ///< rotation of the right image about the principal point, radians
  double scale = 0.0;     ///< vertical focal mismatch of the right camera (fy right / left - 1)
  /// Horizontal focal mismatch (fx right / left - 1): not observable; the monitor sets it to
  /// `scale` when configured to correct columns, else 0.
  double scale_columns = 0.0;

  /// Largest displacement the residual causes within an image of the camera's size, pixels.
  double MaxDisplacementPx(const StereoCamera& camera) const;
  /// Where an ideally rectified right pixel p appears in the actual right image.
  cv::Point2d Apply(const StereoCamera& camera, cv::Point2d p) const;
};

/// The monitor's state, for reports.
struct RectificationHealth {
  RectificationResidual estimate;   ///< current estimate of the total residual
  RectificationResidual stddev;     ///< its standard errors
  RectificationResidual applied;    ///< the correction the right images get now
  bool correcting = false;          ///< the right images are being resampled
  int keyframes = 0;                ///< keyframes measured so far
  int points = 0;                   ///< vertical disparities in the current window
  double rms_px = 0.0;              ///< robust RMS of the fit's residuals, pixels
  long first_corrected_frame = -1;  ///< first frame whose right image was corrected, -1: none
  bool warn = false;                ///< the estimate displaces some pixel by more than warn_px
  /// One line: "dy 0.58 +- 0.01 px, roll 0.049 +- 0.001 deg, scale 1.2e-04 (corrected ...)".
  std::string Describe() const;
};

class RectificationMonitor {
 public:
  RectificationMonitor(const StereoCamera& camera, const RectificationConfig& config);

  /// The right image as an ideally rectified one: resampled through the applied correction,
  /// or `right` itself (not copied) when there is none.
  cv::Mat Correct(const cv::Mat& right) const;
  /// Measures the vertical disparities of a keyframe's stereo matches on its left image and
  /// its (already corrected) right image, refits, and updates the correction from the next
  /// frame on. `frame_index` is only recorded.
  void AddKeyframe(const cv::Mat& left, const cv::Mat& right_corrected,
                   const StereoFeatures& features, long frame_index);
  const RectificationHealth& health() const { return health_; }

 private:
  struct Sample {
    double u = 0.0, v = 0.0, dv = 0.0;  ///< centred right column, centred left row, total dv
  };
  void Fit();

  StereoCamera camera_;
  RectificationConfig config_;
  std::deque<std::vector<Sample>> window_;  ///< per keyframe, newest last
  RectificationHealth health_;
};

}  // namespace furrow::frontend

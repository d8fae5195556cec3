#include "tracking_measure.hpp"

#include <cmath>

#include "tracking_align.hpp"

namespace furrow::frontend::internal {
namespace {

Eigen::Vector2d Pixel(const cv::KeyPoint& kp) {
  return {static_cast<double>(kp.pt.x), static_cast<double>(kp.pt.y)};
}

double OctaveScale(const cv::KeyPoint& kp, const FrontendConfig& config) {
  return std::pow(config.orb.scale_factor, kp.octave);
}

AlignOptions TemporalOptions(const TrackingConfig& tracking, double scale, double max_shift) {
  AlignOptions options;
  options.half_window = tracking.align_half_window_px;
  options.min_ncc = tracking.align_min_ncc;
  options.max_shift = max_shift;
  options.model = tracking.align_homography ? WarpModel::kHomography : WarpModel::kAffine;
  options.initial_scale = scale;
  options.remove_ramp = tracking.align_remove_ramp;
  options.min_update_px = tracking.align_min_update_px;
  options.iterations = tracking.align_iterations;
  return options;
}

AlignOptions StereoOptions(const TrackingConfig& tracking) {
  AlignOptions options;
  options.half_window = tracking.stereo_half_window_px;
  options.min_ncc = tracking.align_min_ncc;
  options.max_shift = tracking.align_max_shift_px;
  options.model = WarpModel::kHorizontal;
  options.remove_ramp = tracking.align_remove_ramp;
  options.min_update_px = tracking.align_min_update_px;
  return options;
}

/// Disparity of the left patch at uv aligned along the row of `right` from start_disparity.
std::optional<double> AlignDisparity(const cv::Mat& left, const Eigen::Vector2d& uv,
                                     const cv::Mat& right, double start_disparity,
                                     const TrackingConfig& tracking, AlignScratch* scratch) {
  const std::optional<Eigen::Vector2d> uv_right = AlignPatch(
      left, uv, right, {uv.x() - start_disparity, uv.y()}, StereoOptions(tracking), scratch);
  if (!uv_right || !(uv.x() - uv_right->x() > 0.0)) return std::nullopt;
  return uv.x() - uv_right->x();
}

/// Keyframe point r aligned from start_uv in the current left image (zoom `scale`, range
/// shift_scale x the configured one), then its disparity aligned from start_disparity.
std::optional<Measured> AlignPoint(const FrameView& keyframe, const FrameView& current, int r,
                                   const Eigen::Vector2d& start_uv, double start_disparity,
                                   double scale, double shift_scale, const FrontendConfig& config,
                                   AlignScratch* scratch) {
  const cv::KeyPoint& kp = keyframe.features.left[static_cast<std::size_t>(r)];
  const TrackingConfig& tracking = config.tracking;
  const std::optional<Eigen::Vector2d> uv = AlignPatch(
      keyframe.left, Pixel(kp), current.left, start_uv,
      TemporalOptions(tracking, scale,
                      shift_scale * tracking.align_max_shift_px * OctaveScale(kp, config)),
      scratch);
  if (!uv) return std::nullopt;
  const std::optional<double> d =
      AlignDisparity(current.left, *uv, current.right, start_disparity, tracking, scratch);
  if (!d) return std::nullopt;
  return Measured{r, -1, *uv, *d, true};
}

/// Z in the keyframe over Z in the current camera: how much a keyframe patch grows.
double Zoom(const Eigen::Vector3d& p_kf, const Pose& T_c_kf) {
  const double z_c = (T_c_kf * p_kf).z();
  return z_c > 0.0 ? p_kf.z() / z_c : 1.0;
}

}  // namespace

std::vector<Measured> MeasureMatches(const FrameView& keyframe, const FrameView& current,
                                     const std::vector<GuidedMatch>& matches, const Pose& T_c_kf,
                                     const FrontendConfig& config) {
  std::vector<Measured> measured;
  measured.reserve(matches.size());
  AlignScratch scratch;
  for (const GuidedMatch& m : matches) {
    const std::size_t c = static_cast<std::size_t>(m.cur);
    const Eigen::Vector2d uv = Pixel(current.features.left[c]);
    const double disparity = current.features.disparity[c];
    std::optional<Measured> x;
    if (config.tracking.subpixel_alignment) {
      const double zoom = Zoom(keyframe.features.points_c[static_cast<std::size_t>(m.ref)], T_c_kf);
      x = AlignPoint(keyframe, current, m.ref, uv, disparity, zoom, 1.0, config, &scratch);
    }
    if (!x) x = Measured{m.ref, m.cur, uv, disparity, false};
    x->cur = m.cur;
    measured.push_back(*x);
  }
  return measured;
}

std::vector<Measured> MeasureByProjection(const FrameView& keyframe, const FrameView& current,
                                          const Pose& T_c_kf, const std::vector<Measured>& measured,
                                          const StereoCamera& camera, const FrontendConfig& config,
                                          double shift_scale) {
  std::vector<bool> done(keyframe.features.size(), false);
  for (const Measured& x : measured)
    done[static_cast<std::size_t>(x.ref)] = true;
  std::vector<Measured> found;
  const double border = config.tracking.align_half_window_px + 3.0;
  AlignScratch scratch;
  for (std::size_t r = 0; r < keyframe.features.size(); ++r) {
    if (done[r]) continue;
    const Eigen::Vector3d& p_kf = keyframe.features.points_c[r];
    const Eigen::Vector3d p_c = T_c_kf * p_kf;
    if (!(p_c.z() > 0.0)) continue;
    const Eigen::Vector3d z = ProjectStereo(camera, p_c);
    if (!camera.InImage(z.head<2>(), border) || z.z() < border) continue;
    const std::optional<Measured> x =
        AlignPoint(keyframe, current, static_cast<int>(r), z.head<2>(), z.x() - z.z(),
                   p_kf.z() / p_c.z(), shift_scale, config, &scratch);
    if (x) found.push_back(*x);
  }
  return found;
}

StereoObservation Observe(const Measured& x, const StereoFeatures& keyframe,
                          const StereoFeatures& current, const StereoCamera& camera,
                          const FrontendConfig& config) {
  const TrackingConfig& tracking = config.tracking;
  const std::size_t r = static_cast<std::size_t>(x.ref);
  const double sigma_cur =
      x.aligned ? tracking.align_sigma_px
                : tracking.pixel_sigma_px *
                      OctaveScale(current.left[static_cast<std::size_t>(x.cur)], config);
  const double sigma_kf =
      x.aligned ? 0.0 : tracking.pixel_sigma_px * OctaveScale(keyframe.left[r], config);
  StereoObservation obs;
  obs.p_m = keyframe.points_c[r];
  obs.z = {x.uv.x(), x.uv.y(), x.uv.x() - x.disparity};
  obs.cov_z = StereoMeasurementCovariance(sigma_cur, tracking.disparity_sigma_px);
  if (tracking.point_covariance) {
    obs.cov_p_m = StereoPointCovariance(
        camera, obs.p_m, StereoMeasurementCovariance(sigma_kf, tracking.disparity_sigma_px));
  }
  return obs;
}

int RefineDisparities(const cv::Mat& left, const cv::Mat& right, const StereoCamera& camera,
                      const TrackingConfig& config, StereoFeatures* features) {
  int refined = 0;
  AlignScratch scratch;
  for (std::size_t i = 0; i < features->size(); ++i) {
    const Eigen::Vector2d uv = Pixel(features->left[i]);
    const std::optional<double> d =
        AlignDisparity(left, uv, right, features->disparity[i], config, &scratch);
    if (!d) continue;
    const std::optional<Eigen::Vector3d> p = camera.BackProject(uv, *d);
    if (!p) continue;
    features->disparity[i] = *d;
    features->right[i].pt.x = static_cast<float>(uv.x() - *d);
    features->points_c[i] = *p;
    ++refined;
  }
  return refined;
}

}  // namespace furrow::frontend::internal

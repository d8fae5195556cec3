// RANSAC PnP of the improved mode (ALGORITHM.md 6.3): minimal AP3P hypotheses on three match
// points, scored on the query's left pixels with a threshold scaled by the query keypoint's
// octave; adaptive stop N = ln(1 - p) / ln(1 - w^3). The best hypothesis is refined on its
// inliers by the frontend's stereo Gauss-Newton, then on all points from the refined pose; the
// final J^T W J over the inliers is the information of T_m_q.
#include "furrow/loop/geometry.hpp"

#include <Eigen/Core>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <random>

#include "furrow/frontend/refine.hpp"

namespace furrow::loop {
namespace {

struct Hypothesis {
  Pose T_q_m;
  std::vector<int> inliers;
};

/// Solutions of AP3P on three points (T_q_m each).
std::vector<Pose> MinimalSolutions(const std::vector<PointMatch>& points, const int idx[3],
                                   const EntryFeatures& query, const cv::Mat& K) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (int j = 0; j < 3; ++j) {
    const PointMatch& pm = points[static_cast<std::size_t>(idx[j])];
    const StereoKeypoint& k = query.keypoints[static_cast<std::size_t>(pm.query_index)];
    object.emplace_back(pm.p_m.x(), pm.p_m.y(), pm.p_m.z());
    image.emplace_back(static_cast<double>(k.u_left), static_cast<double>(k.v_left));
  }
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<Pose> out;
  try {
    cv::solveP3P(object, image, K, cv::noArray(), rvecs, tvecs, cv::SOLVEPNP_AP3P);
  } catch (const cv::Exception&) {
    return out;  // degenerate sample (collinear points)
  }
  for (std::size_t s = 0; s < rvecs.size(); ++s) {
    cv::Mat R_cv;
    cv::Rodrigues(rvecs[s], R_cv);
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    cv::cv2eigen(R_cv, R);
    cv::cv2eigen(tvecs[s], t);
    if (R.allFinite() && t.allFinite()) out.emplace_back(R, t);
  }
  return out;
}

/// The scoring data of RANSAC as flat arrays (the inner loop runs once per hypothesis).
struct ScoringData {
  std::vector<double> xyz;           ///< match points, 3 per point
  std::vector<double> uv;            ///< query left pixels, 2 per point
  std::vector<double> threshold_sq;  ///< squared inlier threshold per point, px^2
};

ScoringData MakeScoringData(const std::vector<PointMatch>& points, const EntryFeatures& query,
                            const GeometryConfig& config) {
  ScoringData data;
  for (const PointMatch& pm : points) {
    const StereoKeypoint& k = query.keypoints[static_cast<std::size_t>(pm.query_index)];
    data.xyz.insert(data.xyz.end(), {pm.p_m.x(), pm.p_m.y(), pm.p_m.z()});
    data.uv.insert(data.uv.end(), {static_cast<double>(k.u_left), static_cast<double>(k.v_left)});
    const double thr = config.ransac_threshold_px * std::pow(config.scale_factor, k.octave);
    data.threshold_sq.push_back(thr * thr);
  }
  return data;
}

/// Inliers of T_q_m: left reprojection error within the point's threshold, positive depth.
/// With `out` null only counts.
int CountInliers(const ScoringData& data, const StereoCamera& camera, const Pose& T_q_m,
                 std::vector<int>* out) {
  const Eigen::Matrix3d R = T_q_m.rotation();
  const Eigen::Vector3d& t = T_q_m.translation();
  const double r[9] = {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1),
                       R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
  const double tx = t.x(), ty = t.y(), tz = t.z();
  int count = 0;
  const std::size_t n = data.threshold_sq.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = &data.xyz[3 * i];
    const double z = r[6] * p[0] + r[7] * p[1] + r[8] * p[2] + tz;
    if (!(z > 1e-6)) continue;
    const double x = r[0] * p[0] + r[1] * p[1] + r[2] * p[2] + tx;
    const double y = r[3] * p[0] + r[4] * p[1] + r[5] * p[2] + ty;
    const double du = camera.fx * x / z + camera.cx - data.uv[2 * i];
    const double dv = camera.fy * y / z + camera.cy - data.uv[2 * i + 1];
    if (du * du + dv * dv > data.threshold_sq[i]) continue;
    ++count;
    if (out != nullptr) out->push_back(static_cast<int>(i));
  }
  return count;
}

Hypothesis Ransac(const std::vector<PointMatch>& points, const EntryFeatures& query,
                  const StereoCamera& camera, const GeometryConfig& config, std::uint64_t seed) {
  const ScoringData data = MakeScoringData(points, query, config);
  cv::Mat K;
  cv::eigen2cv(camera.K(), K);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(points.size()) - 1);
  Hypothesis best;
  int best_count = 0;
  double needed = config.ransac_iterations;
  for (int it = 0; it < config.ransac_iterations && it < needed; ++it) {
    const int idx[3] = {pick(rng), pick(rng), pick(rng)};
    if (idx[0] == idx[1] || idx[0] == idx[2] || idx[1] == idx[2]) continue;
    for (const Pose& T_q_m : MinimalSolutions(points, idx, query, K)) {
      const int count = CountInliers(data, camera, T_q_m, nullptr);
      if (count <= best_count) continue;
      best_count = count;
      best.T_q_m = T_q_m;
      const double w = static_cast<double>(count) / static_cast<double>(points.size());
      const double miss = 1.0 - w * w * w;
      needed = miss <= 0.0 ? 0.0 : std::log(1.0 - config.ransac_confidence) / std::log(miss);
    }
  }
  if (best_count > 0) CountInliers(data, camera, best.T_q_m, &best.inliers);
  return best;
}

frontend::StereoObservation Observation(const PointMatch& pm, const EntryFeatures& query,
                                        const GeometryConfig& config) {
  const StereoKeypoint& q = query.keypoints[static_cast<std::size_t>(pm.query_index)];
  const double sigma_q = config.pixel_sigma_px * std::pow(config.scale_factor, q.octave);
  frontend::StereoObservation obs;
  obs.p_m = pm.p_m;
  obs.cov_p_m = pm.cov_p_m;
  obs.z = Eigen::Vector3d(q.u_left, q.v_left, q.u_right);
  obs.cov_z = frontend::StereoMeasurementCovariance(sigma_q, config.disparity_sigma_px);
  return obs;
}

}  // namespace

PnpOutcome RansacPnp(const std::vector<PointMatch>& points, const EntryFeatures& query,
                     const StereoCamera& camera, const GeometryConfig& config, std::uint64_t seed) {
  PnpOutcome out;
  if (points.size() < 4) return out;
  const Hypothesis best = Ransac(points, query, camera, config, seed);
  out.ransac_inliers = static_cast<int>(best.inliers.size());
  if (out.ransac_inliers < std::max(4, config.min_inliers)) return out;

  // Refine on the RANSAC inliers, then once more on every point from that pose: a minimal
  // sample's pose is too coarse to pick the inliers (noisy far points), the refined one is not.
  std::vector<frontend::StereoObservation> all, selected;
  for (const PointMatch& pm : points)
    all.push_back(Observation(pm, query, config));
  for (int i : best.inliers)
    selected.push_back(all[static_cast<std::size_t>(i)]);
  frontend::RefineOptions refine;
  refine.outlier_chi2 = config.outlier_chi2;
  refine.huber_delta = config.huber_delta;
  refine.rounds = config.refine_rounds;
  refine.iterations = config.refine_iterations;
  frontend::RefineOptions coarse_options = refine;
  coarse_options.rounds = 1;  // plain Gauss-Newton: the RANSAC inliers are clean enough
  const frontend::RefineResult coarse =
      frontend::RefineStereoPose(selected, best.T_q_m.Inverse(), camera, coarse_options);
  const frontend::RefineResult r = frontend::RefineStereoPose(all, coarse.T_m_c, camera, refine);
  for (std::size_t j = 0; j < r.inlier.size(); ++j) {
    if (r.inlier[j]) out.inliers.push_back(static_cast<int>(j));
  }
  out.T_m_q = r.T_m_c;
  out.information = r.information;
  out.rms_px = r.rms_px;
  const double ratio = static_cast<double>(r.inliers) / static_cast<double>(points.size());
  out.ok = r.inliers >= config.min_inliers && ratio >= config.min_inlier_ratio &&
           r.T_m_c.IsFinite() && r.information.allFinite();
  return out;
}

}  // namespace furrow::loop

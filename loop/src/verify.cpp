// The geometric check of one (query, match) pair in each mode (ALGORITHM.md 4.4, 5, 6).
#include "furrow/loop/geometry.hpp"

#include <Eigen/Core>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace furrow::loop {
namespace {

cv::Point2d LeftPixel(const StereoKeypoint& k) {
  return {static_cast<double>(k.u_left), static_cast<double>(k.v_left)};
}

/// SLD: cv::solvePnP(SOLVEPNP_ITERATIVE) on every point, no RANSAC and no inlier test; here with
/// the rectified K (SLD's unrectified-K bug has no meaning for rectified input).
void FaithfulPnp(const std::vector<PointMatch>& points, const EntryFeatures& query,
                 const StereoCamera& camera, GeometryResult* result) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const PointMatch& pm : points) {
    object.emplace_back(pm.p_m.x(), pm.p_m.y(), pm.p_m.z());
    image.push_back(LeftPixel(query.keypoints[static_cast<std::size_t>(pm.query_index)]));
  }
  cv::Mat K, rvec, tvec;
  cv::eigen2cv(camera.K(), K);
  try {
    if (!cv::solvePnP(object, image, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_ITERATIVE)) {
      return;
    }
  } catch (const cv::Exception&) {
    return;
  }
  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(R_cv, R);
  cv::cv2eigen(tvec, t);
  if (!R.allFinite() || !t.allFinite()) return;
  const Pose T_q_m(R, t);
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p_q = T_q_m * points[i].p_m;
    const Eigen::Vector2d uv(camera.fx * p_q.x() / p_q.z() + camera.cx,
                             camera.fy * p_q.y() / p_q.z() + camera.cy);
    sum_sq += (uv - Eigen::Vector2d(image[i].x, image[i].y)).squaredNorm();
  }
  result->ok = result->has_pose = true;
  result->T_m_q = T_q_m.Inverse();
  result->inliers = points;
  result->diag.inliers = static_cast<int>(points.size());
  result->diag.rms_px = std::sqrt(sum_sq / (2.0 * static_cast<double>(points.size())));
}

/// DLD GEOM_EXHAUSTIVE: left ratio matches, then F-RANSAC needing min_matches inliers. DVision
/// stops at the first hypothesis with enough inliers; OpenCV's RANSAC keeps the best, which
/// passes exactly when such a hypothesis exists (up to sampling).
GeometryResult VerifyMono(const EntryFeatures& query, const EntryFeatures& match,
                          const GeometryConfig& config) {
  GeometryResult result;
  const std::vector<Match> matches = RatioMatches(match.left, query.left, config.ratio);
  result.diag.matches_left = static_cast<int>(matches.size());
  if (result.diag.matches_left < std::max(8, config.min_matches)) return result;
  std::vector<cv::Point2d> p_m, p_q;
  for (const Match& m : matches) {
    p_m.push_back(LeftPixel(match.keypoints[static_cast<std::size_t>(m.match_index)]));
    p_q.push_back(LeftPixel(query.keypoints[static_cast<std::size_t>(m.query_index)]));
  }
  std::vector<unsigned char> mask;
  const cv::Mat F = cv::findFundamentalMat(p_m, p_q, cv::FM_RANSAC, config.f_threshold_px,
                                           config.f_confidence, config.f_iterations, mask);
  int inliers = 0;
  for (unsigned char c : mask)
    inliers += c != 0 ? 1 : 0;
  result.diag.ransac_inliers = result.diag.inliers = F.empty() ? 0 : inliers;
  result.ok = result.diag.inliers >= config.min_matches;
  return result;
}

}  // namespace

GeometryResult VerifyPair(const EntryFeatures& query, const EntryFeatures& match,
                          const StereoCamera& camera, const GeometryConfig& config, Mode mode,
                          std::uint64_t seed) {
  if (mode == Mode::kMono) return VerifyMono(query, match, config);
  GeometryResult result;
  GeometryDiagnostics& diag = result.diag;
  const std::vector<Match> left = RatioMatches(match.left, query.left, config.ratio);
  diag.matches_left = static_cast<int>(left.size());
  if (diag.matches_left < config.min_matches) return result;  // right not matched: -1
  const std::vector<Match> right = RatioMatches(match.right, query.right, config.ratio);
  diag.matches_right = static_cast<int>(right.size());
  if (diag.matches_right < config.min_matches) return result;
  const std::vector<Match> both = IntersectMatches(left, right, static_cast<int>(match.size()));
  diag.four_way = static_cast<int>(both.size());
  if (diag.four_way < config.min_matches) return result;
  const std::vector<PointMatch> points = TriangulateInBand(both, match, camera, config, mode);
  diag.in_band = static_cast<int>(points.size());
  if (diag.in_band < config.min_matches) return result;

  if (mode == Mode::kFaithful) {
    FaithfulPnp(points, query, camera, &result);
    return result;
  }
  const PnpOutcome pnp = RansacPnp(points, query, camera, config, seed);
  diag.ransac_inliers = pnp.ransac_inliers;
  diag.inliers = static_cast<int>(pnp.inliers.size());
  diag.rms_px = pnp.rms_px;
  if (!pnp.ok) return result;
  result.ok = result.has_pose = true;
  result.T_m_q = pnp.T_m_q;
  result.information = pnp.information;
  for (int i : pnp.inliers)
    result.inliers.push_back(points[static_cast<std::size_t>(i)]);
  return result;
}

}  // namespace furrow::loop

// 4-way stereo matching and triangulation (ALGORITHM.md 4.4, 5.1-5.3, 6.1).
#include "furrow/loop/matching.hpp"

#include <cmath>
#include <limits>

#include "furrow/frontend/refine.hpp"
#include "hot.hpp"

namespace furrow::loop {

EntryFeatures MakeEntryFeatures(const frontend::StereoFeatures& features) {
  EntryFeatures out;
  out.left = vocab::DescriptorsFromMat(features.left_descriptors);
  out.right = vocab::DescriptorsFromMat(features.right_descriptors);
  out.keypoints.reserve(features.size());
  for (std::size_t m = 0; m < features.size(); ++m) {
    const cv::KeyPoint& l = features.left[m];
    const cv::KeyPoint& r = features.right[m];
    out.keypoints.push_back({l.pt.x, l.pt.y, r.pt.x, r.pt.y, l.octave});
  }
  return out;
}

namespace {

struct NearestTwo {
  int best = -1;  ///< index into `to`, -1 when `to` is empty
  int d1 = std::numeric_limits<int>::max(), d2 = std::numeric_limits<int>::max();
};

/// Nearest and second-nearest distance of every `from` descriptor among `to` (exhaustive).
FURROW_LOOP_HOT
void FindNearestTwo(const vocab::Descriptors& from, const vocab::Descriptors& to,
                    std::vector<NearestTwo>* out) {
  out->assign(from.size(), NearestTwo{});
  for (std::size_t a = 0; a < from.size(); ++a) {
    NearestTwo& n = (*out)[a];
    for (std::size_t b = 0; b < to.size(); ++b) {
      const int d = vocab::Hamming(from[a], to[b]);
      if (d < n.d1) {
        n.d2 = n.d1;
        n.d1 = d;
        n.best = static_cast<int>(b);
      } else if (d < n.d2) {
        n.d2 = d;
      }
    }
  }
}

}  // namespace

std::vector<Match> RatioMatches(const vocab::Descriptors& from, const vocab::Descriptors& to,
                                double ratio) {
  constexpr int kNone = -1;
  std::vector<NearestTwo> nearest;
  FindNearestTwo(from, to, &nearest);
  std::vector<int> owner(to.size(), kNone);  // to index -> position in `accepted`
  std::vector<Match> accepted;
  std::vector<bool> dropped;
  for (std::size_t a = 0; a < from.size(); ++a) {
    const NearestTwo& n = nearest[a];
    if (n.best == kNone) continue;
    if (n.d2 == 0 || static_cast<double>(n.d1) > ratio * static_cast<double>(n.d2)) continue;
    int& slot = owner[static_cast<std::size_t>(n.best)];
    if (slot != kNone) {
      if (n.d1 >= accepted[static_cast<std::size_t>(slot)].distance) continue;
      dropped[static_cast<std::size_t>(slot)] = true;  // the nearer one takes the target
    }
    slot = static_cast<int>(accepted.size());
    accepted.push_back({static_cast<int>(a), n.best, n.d1});
    dropped.push_back(false);
  }
  std::vector<Match> out;
  out.reserve(accepted.size());
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    if (!dropped[i]) out.push_back(accepted[i]);
  }
  return out;
}

std::vector<Match> IntersectMatches(const std::vector<Match>& left, const std::vector<Match>& right,
                                    int match_size) {
  std::vector<int> right_of(static_cast<std::size_t>(match_size), -1);
  for (const Match& m : right)
    right_of[static_cast<std::size_t>(m.match_index)] = m.query_index;
  std::vector<Match> out;
  for (const Match& m : left) {
    if (right_of[static_cast<std::size_t>(m.match_index)] == m.query_index) out.push_back(m);
  }
  return out;
}

std::vector<PointMatch> TriangulateInBand(const std::vector<Match>& matches,
                                          const EntryFeatures& match, const StereoCamera& camera,
                                          const GeometryConfig& config, Mode mode) {
  std::vector<PointMatch> out;
  out.reserve(matches.size());
  // SLD stores near/far as int: 0.4 m becomes 0 (ALGORITHM.md 5.3, 6.1).
  const double near_faithful = std::trunc(config.min_depth_m);
  const double far_faithful = std::trunc(config.max_depth_m);
  for (const Match& m : matches) {
    const StereoKeypoint& k = match.keypoints[static_cast<std::size_t>(m.match_index)];
    const double d = static_cast<double>(k.u_left) - static_cast<double>(k.u_right);
    const double z = camera.Bf() / d;
    const double v = 0.5 * (static_cast<double>(k.v_left) + static_cast<double>(k.v_right));
    const Eigen::Vector3d p((static_cast<double>(k.u_left) - camera.cx) * z / camera.fx,
                            (v - camera.cy) * z / camera.fy, z);
    bool keep = false;
    if (mode == Mode::kImproved) {
      keep = d > 0.0 && z > config.min_depth_m && z < config.max_depth_m;
    } else {
      const double norm = p.norm();
      keep = norm > near_faithful && norm < far_faithful;  // false for NaN
    }
    if (!keep) continue;
    const double sigma = config.pixel_sigma_px * std::pow(config.scale_factor, k.octave);
    const Eigen::Matrix3d cov_z =
        frontend::StereoMeasurementCovariance(sigma, config.disparity_sigma_px);
    Eigen::Matrix3d cov_p = Eigen::Matrix3d::Zero();
    if (d > 0.0) cov_p = frontend::StereoPointCovariance(camera, p, cov_z);
    out.push_back({m.match_index, m.query_index, p, cov_p});
  }
  return out;
}

}  // namespace furrow::loop

// Exact ground truth: (1) the disparity measured in the rendered pair by block matching equals
// f b / Z of the rendered depth, on the ground and on objects; (2) a point drawn at pixel u in
// frame i, lifted with its depth and the ground truth, is drawn where it projects in frame j.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "furrow/core/statistics.hpp"
#include "furrow/sim/simulator.hpp"
#include "sim_fixture.hpp"

namespace furrow::sim {
namespace {

constexpr int kR = 4;  // 9x9 windows

/// True when the depth in `box` has no step: inverse depth is affine in the pixel coordinates
/// on a plane, so its second differences stay near zero on smooth surfaces.
bool SmoothDepth(const cv::Mat& depth, const cv::Rect& box) {
  for (int y = box.y + 1; y < box.y + box.height - 1; ++y) {
    for (int x = box.x + 1; x < box.x + box.width - 1; ++x) {
      const auto w = [&](int dx, int dy) {
        return 1.0 / static_cast<double>(depth.at<float>(y + dy, x + dx));
      };
      const double c = w(0, 0);
      if (std::abs(w(-1, 0) + w(1, 0) - 2 * c) > 0.003 * c ||
          std::abs(w(0, -1) + w(0, 1) - 2 * c) > 0.003 * c) {
        return false;
      }
    }
  }
  return true;
}

/// True when the (2r+1)^2 window at (u, v), and a `margin` around it (antialiased silhouettes
/// blend two surfaces; a curved object's outline differs between the two views), sees one
/// surface class at smoothly varying depth (one object), with texture (gray level s.d.).
bool Matchable(const SimFrame& f, int u, int v, int r, std::uint8_t surface, int margin = 1,
               double texture = 6.0) {
  const int m = r + margin;
  if (u < m || v < m || u + m >= f.depth.cols || v + m >= f.depth.rows) return false;
  const cv::Rect box(u - r, v - r, 2 * r + 1, 2 * r + 1),
      around(u - m, v - m, 2 * m + 1, 2 * m + 1);
  double lo, hi;
  cv::minMaxLoc(f.depth(around), &lo, &hi);
  if (lo <= 0 || hi / lo > 1.15) return false;
  if (cv::countNonZero(f.surface(around) != surface) > 0) return false;
  if (!SmoothDepth(f.depth, around)) return false;
  cv::Scalar mean, sd;
  cv::meanStdDev(f.stereo.left(box), mean, sd);
  return sd[0] > texture;
}

/// SAD between the left window at (u, v) and the right one at (u - d, v), on images low-passed
/// beforehand (Gaussian, 1 px) so that linear interpolation does not pull the minimum towards
/// integer disparities ("pixel locking").
double Sad(const cv::Mat& L, const cv::Mat& R, int u, int v, double d) {
  const int i = static_cast<int>(std::floor(u - d));
  const double a = (u - d) - i;
  double sad = 0;
  for (int y = v - kR; y <= v + kR; ++y) {
    const float *l = L.ptr<float>(y), *r = R.ptr<float>(y);
    for (int x = -kR; x <= kR; ++x) {
      sad += std::abs(static_cast<double>(l[u + x]) - ((1 - a) * static_cast<double>(r[i + x]) +
                                                       a * static_cast<double>(r[i + x + 1])));
    }
  }
  return sad;
}

/// Disparity at left pixel (u, v) by SAD over d in d0 +- 3 px (0.05 px steps, parabola), or
/// NaN when the minimum is not unique (a cost within 20 % of it more than 1 px away, as
/// periodic textures give).
double MatchDisparity(const cv::Mat& left, const cv::Mat& right, int u, int v, double d0) {
  const double step = 0.05;
  std::vector<double> cost;
  for (double d = d0 - 3; d <= d0 + 3 + 1e-9; d += step)
    cost.push_back(Sad(left, right, u, v, d));
  const auto k =
      static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  for (std::size_t i = 0; i < cost.size(); ++i) {
    const double apart = std::abs(static_cast<double>(i) - static_cast<double>(k)) * step;
    if (apart > 1.0 && cost[i] < 1.2 * cost[k]) return std::nan("");
  }
  double offset = 0;
  if (k > 0 && k + 1 < cost.size()) {
    const double den = cost[k - 1] - 2 * cost[k] + cost[k + 1];
    if (den > 0) offset = 0.5 * (cost[k - 1] - cost[k + 1]) / den;
  }
  return d0 - 3 + (static_cast<double>(k) + offset) * step;
}

/// |measured - f b / Z| at matchable grid pixels of `surface` with depth in [z_lo, z_hi].
std::vector<double> DisparityErrors(const SimFrame& f, const StereoCamera& cam,
                                    std::uint8_t surface, double z_lo, double z_hi, int step) {
  std::vector<double> errors;
  cv::Mat left, right;
  f.stereo.left.convertTo(left, CV_32F);
  f.stereo.right.convertTo(right, CV_32F);
  cv::GaussianBlur(left, left, {0, 0}, 1.0);
  cv::GaussianBlur(right, right, {0, 0}, 1.0);
  for (int v = kR; v < f.depth.rows - kR; v += step) {
    for (int u = kR; u < f.depth.cols - kR; u += step) {
      const double z = f.depth.at<float>(v, u);
      const bool object = surface == 2;
      if (z < z_lo || z > z_hi ||
          !Matchable(f, u, v, kR, surface, object ? 2 : 1, object ? 10 : 6)) {
        continue;
      }
      const double d = cam.Bf() / z;
      if (u - d - kR - 4 < 0) continue;
      const double measured = MatchDisparity(left, right, u, v, d);
      if (!std::isnan(measured)) errors.push_back(std::abs(measured - d));
    }
  }
  return errors;
}

void Print(const char* what, const SampleStats& s) {
  std::cout << "[ sim ] " << what << ": " << s.count << " windows, |error| median " << s.median
            << " px, p95 " << s.p95 << " px, max " << s.max << " px\n";
}

TEST(Geometry, GroundDisparityMatchesDepth) {
  const Simulator& sim = testing::Shared();
  std::vector<double> errors;
  for (std::size_t i : {60u, 420u}) {
    const auto e = DisparityErrors(sim.Render(i), sim.Camera(), 1, 2.0, 40.0, 9);
    errors.insert(errors.end(), e.begin(), e.end());
  }
  const SampleStats s = Summarise(errors);
  Print("ground disparity vs f*b/Z", s);
  ASSERT_GT(s.count, 300u);
  EXPECT_LT(s.median, 0.15);
  EXPECT_LT(s.p95, 0.5);
}

/// Frames near the headlands with the most object pixels closer than 25 m.
std::vector<SimFrame> ObjectFrames(const Simulator& sim, std::size_t count) {
  std::vector<std::pair<int, SimFrame>> scored;
  const double L = testing::Param(sim, "world.field_length_m");
  for (std::size_t i = 0; i < sim.size(); i += 23) {
    const Eigen::Vector3d& t = sim.GroundTruth()[i].pose.translation();
    if (t.y() > 4.0 && t.y() < L - 4.0) continue;
    SimFrame f = sim.Render(i);
    const int near = cv::countNonZero((f.surface == 2) & (f.depth < 25.0f) & (f.depth > 0.0f));
    scored.emplace_back(near, std::move(f));
    if (scored.size() >= 10) break;
  }
  std::sort(scored.begin(), scored.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<SimFrame> out;
  for (std::size_t k = 0; k < std::min(count, scored.size()); ++k) {
    out.push_back(std::move(scored[k].second));
  }
  return out;
}

TEST(Geometry, ObjectDisparityMatchesDepth) {
  const Simulator& sim = testing::Shared();
  std::vector<double> errors;
  for (const SimFrame& f : ObjectFrames(sim, 4)) {
    const auto e = DisparityErrors(f, sim.Camera(), 2, 1.0, 30.0, 2);
    errors.insert(errors.end(), e.begin(), e.end());
  }
  const SampleStats s = Summarise(errors);
  Print("object disparity vs f*b/Z", s);
  ASSERT_GT(s.count, 40u);
  EXPECT_LT(s.median, 0.2);
  EXPECT_LT(s.p95, 0.5);
}

float Bilinear(const cv::Mat& image, double x, double y) {
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  const float a = static_cast<float>(x - i), b = static_cast<float>(y - j);
  const float* r0 = image.ptr<float>(j) + i;
  const float* r1 = image.ptr<float>(j + 1) + i;
  return (1 - b) * ((1 - a) * r0[0] + a * r0[1]) + b * ((1 - a) * r1[0] + a * r1[1]);
}

/// Where the pixels (u + x, v + y) of frame i's patch land in frame j: each lifted with frame
/// i's depth and moved with the ground truth T_cj_ci. Sampling frame j there gives frame i's
/// patch again when the texture is glued to the world.
std::vector<Eigen::Vector2d> WarpedGrid(const cv::Mat& depth_i, const StereoCamera& cam,
                                        const Pose& T_cj_ci, int u, int v, int r) {
  std::vector<Eigen::Vector2d> grid;
  for (int y = -r; y <= r; ++y) {
    for (int x = -r; x <= r; ++x) {
      const double z = depth_i.at<float>(v + y, u + x);
      grid.push_back(*cam.Project(T_cj_ci * cam.BackProjectDepth({u + x, v + y}, z)));
    }
  }
  return grid;
}

double Ncc(const std::vector<float>& a, const std::vector<float>& b) {
  double ma = 0, mb = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    ma += static_cast<double>(a[k]), mb += static_cast<double>(b[k]);
  ma /= static_cast<double>(a.size()), mb /= static_cast<double>(b.size());
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double da = static_cast<double>(a[k]) - ma, db = static_cast<double>(b[k]) - mb;
    ab += da * db, aa += da * da, bb += db * db;
  }
  return ab / std::sqrt(aa * bb + 1e-12);
}

/// Offset (px) of the best NCC match of frame i's patch among frame j sampled on the warped
/// grid shifted by up to +-1 px, and the NCC without a shift.
void BestMatch(const cv::Mat& li, const cv::Mat& lj, const std::vector<Eigen::Vector2d>& grid,
               int u, int v, int r, double* offset, double* ncc_at_zero) {
  std::vector<float> patch, q(grid.size());
  for (int y = -r; y <= r; ++y) {
    for (int x = -r; x <= r; ++x)
      patch.push_back(li.at<float>(v + y, u + x));
  }
  double best = -2;
  for (double dy = -1; dy <= 1; dy += 0.125) {
    for (double dx = -1; dx <= 1; dx += 0.125) {
      for (std::size_t k = 0; k < grid.size(); ++k) {
        q[k] = Bilinear(lj, grid[k].x() + dx, grid[k].y() + dy);
      }
      const double c = Ncc(patch, q);
      if (c > best) best = c, *offset = std::hypot(dx, dy);
      if (dx == 0 && dy == 0) *ncc_at_zero = c;
    }
  }
}

double DepthAt(const cv::Mat& depth, Eigen::Vector2d uv) {
  cv::Mat z;
  cv::getRectSubPix(depth, {1, 1}, cv::Point2f(uv.x(), uv.y()), z);
  return z.at<float>(0, 0);
}

TEST(Geometry, PointsReprojectWithGroundTruthToWhereTheyAreDrawn) {
  const Simulator& sim = testing::Shared();
  const StereoCamera& cam = sim.Camera();
  constexpr int kP = 5;  // 11x11 patches
  std::vector<double> depth_errors, offsets, nccs;
  for (std::size_t i : {80u, 400u, 1190u}) {
    const std::size_t j = i + 3;
    const SimFrame fi = sim.Render(i), fj = sim.Render(j);
    const Pose T_cj_ci = fj.T_w_c.Inverse() * fi.T_w_c;
    cv::Mat li, lj;
    fi.stereo.left.convertTo(li, CV_32F);
    fj.stereo.left.convertTo(lj, CV_32F);
    for (int v = 12; v < li.rows - 12; v += 6) {
      for (int u = 12; u < li.cols - 12; u += 6) {
        const double z = fi.depth.at<float>(v, u);
        if (z < 2.0 || z > 30.0 || !Matchable(fi, u, v, kP, fi.surface.at<std::uint8_t>(v, u))) {
          continue;
        }
        const Eigen::Vector3d p_j = T_cj_ci * cam.BackProjectDepth({u, v}, z);
        const auto uv = cam.Project(p_j);
        if (!uv || !cam.InImage(*uv, 15)) continue;
        const double rel = std::abs(DepthAt(fj.depth, *uv) - p_j.z()) / p_j.z();
        if (rel > 0.05) continue;  // occluded in frame j, or next to a depth edge
        depth_errors.push_back(rel);
        if (depth_errors.size() % 3 != 0) continue;  // patch matching on a third of them
        double offset = 0, ncc = 0;
        BestMatch(li, lj, WarpedGrid(fi.depth, cam, T_cj_ci, u, v, kP), u, v, kP, &offset, &ncc);
        offsets.push_back(offset);
        nccs.push_back(ncc);
      }
    }
  }
  const SampleStats dz = Summarise(depth_errors), off = Summarise(offsets), ncc = Summarise(nccs);
  std::cout << "[ sim ] reprojection i -> i+3: rendered depth at the projection vs predicted Z, "
            << dz.count << " points, relative error median " << dz.median << ", p95 " << dz.p95
            << "\n";
  Print("reprojection i -> i+3, best warped-patch match offset", off);
  std::cout << "[ sim ] warped-patch NCC at the projection: median " << ncc.median << "\n";
  ASSERT_GT(dz.count, 1000u);
  EXPECT_LT(dz.median, 1e-3);
  EXPECT_LT(dz.p95, 5e-3);
  ASSERT_GT(off.count, 200u);
  EXPECT_LE(off.median, 0.25);
  EXPECT_LE(off.p95, 0.75);
  EXPECT_GT(ncc.median, 0.9);
}

}  // namespace
}  // namespace furrow::sim

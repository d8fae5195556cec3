// Inverse-compositional Lucas-Kanade (Baker & Matthews 2004, sections 3.2 and 4.2). A 3x3 warp
// G maps a template offset x = (dx, dy, 1) to the current image, I(G x) after dehomogenising;
// each iteration solves min sum_x [T(W_d x) - I(G x)]^2 for the increment d with the template's
// steepest-descent images, then G <- G W_d^-1, with
//   W_d = [[1 + d0, d1, d4], [d2, 1 + d3, d5], [d6, d7, 1]].
// Free parameters by model: d4 (horizontal), d4..d5 (translation), d0..d5 (affine), all
// (homography). T and I are unit-norm patches with their mean (and optionally their linear ramp
// in x and y) projected out, as are the steepest-descent images, so a brightness offset, gain or
// illumination gradient (haze varying with distance, vignetting) does not move the solution.
#include "tracking_align.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <vector>

namespace furrow::frontend::internal {
namespace {

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Matrix8 = Eigen::Matrix<double, 8, 8>;

double Bilinear(const cv::Mat& image, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double ax = x - x0, ay = y - y0;
  const uchar* r0 = image.ptr<uchar>(y0) + x0;
  const uchar* r1 = image.ptr<uchar>(y0 + 1) + x0;
  return (1.0 - ay) * ((1.0 - ax) * r0[0] + ax * r0[1]) + ay * ((1.0 - ax) * r1[0] + ax * r1[1]);
}

Eigen::Vector2d Apply(const Eigen::Matrix3d& G, double dx, double dy) {
  const Eigen::Vector3d p = G * Eigen::Vector3d(dx, dy, 1.0);
  return p.head<2>() / p.z();
}

/// The warped square of half size h, with bilinear neighbours, lies in the image: its corners do
/// and the warp keeps a positive depth at each (so the square maps to their convex hull).
bool Inside(const cv::Mat& image, const Eigen::Matrix3d& G, int h) {
  for (const int sx : {-h, h}) {
    for (const int sy : {-h, h}) {
      const Eigen::Vector3d q = G * Eigen::Vector3d(sx, sy, 1.0);
      if (!(q.z() > 1e-6)) return false;
      const Eigen::Vector2d p = q.head<2>() / q.z();
      if (!(p.x() >= 0.0 && p.y() >= 0.0 && p.x() + 1.0 < image.cols && p.y() + 1.0 < image.rows)) {
        return false;
      }
    }
  }
  return true;
}

/// (2h + 1)^2 samples of I(G x), row by row.
std::vector<double> Sample(const cv::Mat& image, const Eigen::Matrix3d& G, int h) {
  std::vector<double> patch;
  patch.reserve(static_cast<std::size_t>((2 * h + 1) * (2 * h + 1)));
  for (int dy = -h; dy <= h; ++dy) {
    for (int dx = -h; dx <= h; ++dx) {
      const Eigen::Vector2d p = Apply(G, dx, dy);
      patch.push_back(Bilinear(image, p.x(), p.y()));
    }
  }
  return patch;
}

Eigen::Matrix3d Translation(const Eigen::Vector2d& uv, double scale) {
  Eigen::Matrix3d G;
  G << scale, 0.0, uv.x(), 0.0, scale, uv.y(), 0.0, 0.0, 1.0;
  return G;
}

/// Removes from a (2h + 1)^2 patch its mean and, with `ramp`, its least-squares linear ramp in x
/// and y (on the symmetric grid 1, x and y are orthogonal, so each is a separate projection).
void ProjectOut(int h, bool ramp, std::vector<double>* patch) {
  double mean = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0;
  std::size_t i = 0;
  for (int y = -h; y <= h; ++y) {
    for (int x = -h; x <= h; ++x, ++i) {
      const double v = (*patch)[i];
      mean += v, sx += v * x, sy += v * y, sxx += static_cast<double>(x * x);
    }
  }
  mean /= static_cast<double>(patch->size());
  const double ax = ramp ? sx / sxx : 0.0, ay = ramp ? sy / sxx : 0.0;  // sum y^2 == sum x^2
  i = 0;
  for (int y = -h; y <= h; ++y) {
    for (int x = -h; x <= h; ++x, ++i)
      (*patch)[i] -= mean + ax * x + ay * y;
  }
}

/// ProjectOut, then divides by the norm; returns the norm (0 for a flat patch).
double Normalise(int h, bool ramp, std::vector<double>* patch) {
  ProjectOut(h, ramp, patch);
  double norm = 0.0;
  for (const double v : *patch)
    norm += v * v;
  norm = std::sqrt(norm);
  if (norm < 1e-6 * static_cast<double>(patch->size())) return 0.0;
  for (double& v : *patch)
    v /= norm;
  return norm;
}

struct Template {
  std::vector<double> values;  ///< normalised patch
  std::vector<Vector8> sd;     ///< steepest-descent images, same normalisation and projection
  Matrix8 H = Matrix8::Zero();
};

/// The normalised template and its steepest-descent images, from a patch one pixel larger.
std::optional<Template> MakeTemplate(const cv::Mat& ref, const Eigen::Vector2d& uv, int h,
                                     bool ramp) {
  const std::vector<double> big = Sample(ref, Translation(uv, 1.0), h + 1);
  const std::size_t w = static_cast<std::size_t>(2 * h + 3);
  Template t;
  std::vector<Eigen::Vector2d> grad;
  for (std::size_t r = 1; r + 1 < w; ++r) {
    for (std::size_t c = 1; c + 1 < w; ++c) {
      const std::size_t i = r * w + c;
      t.values.push_back(big[i]);
      grad.emplace_back(0.5 * (big[i + 1] - big[i - 1]), 0.5 * (big[i + w] - big[i - w]));
    }
  }
  const double norm = Normalise(h, ramp, &t.values);
  if (norm == 0.0) return std::nullopt;
  std::vector<std::vector<double>> images(8, std::vector<double>(grad.size()));
  std::size_t i = 0;
  for (int y = -h; y <= h; ++y) {
    for (int x = -h; x <= h; ++x, ++i) {
      const Eigen::Vector2d g = grad[i] / norm;
      const double radial = g.x() * x + g.y() * y;
      const double sd[8] = {g.x() * x, g.x() * y, g.y() * x,   g.y() * y,
                            g.x(),     g.y(),     -x * radial, -y * radial};
      for (std::size_t k = 0; k < 8; ++k)
        images[k][i] = sd[k];
    }
  }
  for (std::vector<double>& image : images)
    ProjectOut(h, ramp, &image);
  t.sd.assign(grad.size(), Vector8::Zero());
  for (std::size_t j = 0; j < grad.size(); ++j) {
    for (std::size_t k = 0; k < 8; ++k)
      t.sd[j](static_cast<int>(k)) = images[k][j];
    t.H += t.sd[j] * t.sd[j].transpose();
  }
  return t;
}

/// The increment solving the normal equations restricted to the model's free parameters.
std::optional<Vector8> Increment(const Template& t, const Vector8& g, WarpModel model) {
  Vector8 d = Vector8::Zero();
  switch (model) {
    case WarpModel::kHorizontal:
      if (!(t.H(4, 4) > 1e-9)) return std::nullopt;
      d(4) = g(4) / t.H(4, 4);
      return d;
    case WarpModel::kTranslation: {
      const Eigen::Matrix2d H = t.H.block<2, 2>(4, 4);
      if (!(H.determinant() > 1e-12)) return std::nullopt;
      d.segment<2>(4) = H.inverse() * g.segment<2>(4);
      return d;
    }
    case WarpModel::kAffine: {
      const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(t.H.topLeftCorner<6, 6>());
      if (!(ldlt.vectorD().minCoeff() > 1e-9)) return std::nullopt;
      d.head<6>() = ldlt.solve(g.head<6>());
      return d;
    }
    case WarpModel::kHomography: {
      const Eigen::LDLT<Matrix8> ldlt(t.H);
      if (!(ldlt.vectorD().minCoeff() > 1e-12)) return std::nullopt;
      d = ldlt.solve(g);
      return d;
    }
  }
  return std::nullopt;
}

/// G <- G W_d^-1, normalised to G(2, 2) = 1.
bool Compose(const Vector8& d, Eigen::Matrix3d* G) {
  Eigen::Matrix3d W;
  W << 1.0 + d(0), d(1), d(4), d(2), 1.0 + d(3), d(5), d(6), d(7), 1.0;
  if (!(std::abs(W.determinant()) > 1e-6)) return false;
  *G = *G * W.inverse();
  if (!(std::abs((*G)(2, 2)) > 1e-9)) return false;
  *G /= (*G)(2, 2);
  return true;
}

double Ncc(const Template& t, const cv::Mat& cur, const Eigen::Matrix3d& G, int h, bool ramp) {
  std::vector<double> patch = Sample(cur, G, h);
  if (Normalise(h, ramp, &patch) == 0.0) return -1.0;
  double ncc = 0.0;
  for (std::size_t i = 0; i < patch.size(); ++i)
    ncc += patch[i] * t.values[i];
  return ncc;
}

}  // namespace

std::optional<Eigen::Vector2d> AlignPatch(const cv::Mat& ref, const Eigen::Vector2d& ref_uv,
                                          const cv::Mat& cur, const Eigen::Vector2d& init_uv,
                                          const AlignOptions& options) {
  const int h = options.half_window;
  if (!Inside(ref, Translation(ref_uv, 1.0), h + 1)) return std::nullopt;
  const std::optional<Template> t = MakeTemplate(ref, ref_uv, h, options.remove_ramp);
  if (!t) return std::nullopt;
  Eigen::Matrix3d G = Translation(init_uv, options.initial_scale);
  for (int it = 0; it < options.iterations; ++it) {
    if (!Inside(cur, G, h)) return std::nullopt;
    std::vector<double> patch = Sample(cur, G, h);
    if (Normalise(h, options.remove_ramp, &patch) == 0.0) return std::nullopt;
    Vector8 g = Vector8::Zero();
    for (std::size_t i = 0; i < patch.size(); ++i)
      g += t->sd[i] * (patch[i] - t->values[i]);
    const std::optional<Vector8> d = Increment(*t, g, options.model);
    if (!d || !Compose(*d, &G)) return std::nullopt;
    if ((Apply(G, 0.0, 0.0) - init_uv).norm() > options.max_shift) return std::nullopt;
    if (d->squaredNorm() < 1e-8) break;
  }
  if (!Inside(cur, G, h) || Ncc(*t, cur, G, h, options.remove_ramp) < options.min_ncc)
    return std::nullopt;
  return Apply(G, 0.0, 0.0);
}

}  // namespace furrow::frontend::internal

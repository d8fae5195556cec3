// Inverse-compositional Lucas-Kanade (Baker & Matthews 2004, sections 3.2 and 4.2). A 3x3 warp
// G maps a template offset x = (dx, dy, 1) to the current image, I(G x) after dehomogenising;
// each iteration solves min sum_x [T(W_d x) - I(G x)]^2 for the increment d with the template's
// steepest-descent images, then G <- G W_d^-1, with
//   W_d = [[1 + d0, d1, d4], [d2, 1 + d3, d5], [d6, d7, 1]].
// Free parameters by model: d4 (horizontal), d4..d5 (translation), d0..d5 (affine), all
// (homography). T and I are unit-norm patches with their mean (and optionally their linear ramp
// in x and y) projected out, as are the steepest-descent images, so a brightness offset, gain or
// illumination gradient (haze varying with distance, vignetting) does not move the solution.
// For speed: only the free parameters' steepest-descent images are formed and their normal
// matrix is inverted once per template; the current patch is never projected or normalised
// explicitly (Measure: one pass of dot products gives the same gradient and correlation); a
// pure translation samples with one set of bilinear weights, other warps step their coordinates
// along the row; buffers are reused between calls (one set per thread). Iterations stop once an
// update moves the patch centre by less than min_update_px.
#include "tracking_align.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <vector>

namespace furrow::frontend::internal {
/// The normalised template T, its free parameters' raw steepest-descent images R (pixel-major,
/// `params` per pixel), the inverse of the normal matrix S^T S of the images projected like T,
/// S = P R, and S^T T: AlignScratch's buffers, reused between calls. P removes the components along
/// the orthogonal directions 1, x and y (with the ramp), so S^T I = R^T I - c0 sum(I) - cx sum(x I)
/// - cy sum(y I) with c0 = R^T 1 / |1|^2, cx = R^T x / |x|^2, cy = R^T y / |y|^2.
struct AlignBuffers {
  int h = 0, n = 0, params = 0;
  int index[8] = {0};
  std::vector<double> big, values, grad, sd, patch;
  Eigen::Matrix<double, 8, 1> sd_t = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 1> c0 = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 1> cx = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 1> cy = Eigen::Matrix<double, 8, 1>::Zero();
  Eigen::Matrix<double, 8, 8> H_inv = Eigen::Matrix<double, 8, 8>::Zero();
};

namespace {

using Vector8 = Eigen::Matrix<double, 8, 1>;
using Matrix8 = Eigen::Matrix<double, 8, 8>;

/// Bilinear interpolation of an 8-bit image (data, row step) at (x, y) >= 0 (so truncation is
/// the floor).
double Bilinear(const uchar* data, std::size_t step, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double ax = x - x0, ay = y - y0;
  const uchar* r0 = data + static_cast<std::size_t>(y0) * step + static_cast<std::size_t>(x0);
  const uchar* r1 = r0 + step;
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

constexpr int kMaxWidth = 64;  ///< widest patch row Sample interpolates at once

/// (2h + 1)^2 samples of I(G x), row by row, into out (G(2, 2) == 1).
void Sample(const cv::Mat& image, const Eigen::Matrix3d& G, int h, double* out) {
  const int w = 2 * h + 1;
  const uchar* data = image.data;
  const std::size_t step = image.step[0];
  if (G(2, 0) == 0.0 && G(2, 1) == 0.0) {
    if (G(0, 0) == 1.0 && G(1, 1) == 1.0 && G(0, 1) == 0.0 && G(1, 0) == 0.0 && w <= kMaxWidth) {
      // A translation: every sample has the same bilinear weights; interpolate along the rows
      // then between them (loops the compiler vectorises).
      const double x = G(0, 2) - h, y = G(1, 2) - h;
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const double ax = x - x0, ay = y - y0;
      double rows[2][kMaxWidth];
      for (int r = 0; r <= w; ++r) {
        const uchar* p = data + static_cast<std::size_t>(y0 + r) * step + x0;
        double* row = rows[r % 2];
        for (int c = 0; c < w; ++c)
          row[c] = (1.0 - ax) * p[c] + ax * p[c + 1];
        if (r == 0) continue;
        const double* above = rows[(r - 1) % 2];
        for (int c = 0; c < w; ++c, ++out)
          *out = (1.0 - ay) * above[c] + ay * row[c];
      }
      return;
    }
    for (int dy = -h; dy <= h; ++dy) {
      double x = G(0, 2) + G(0, 1) * dy - G(0, 0) * h, y = G(1, 2) + G(1, 1) * dy - G(1, 0) * h;
      for (int dx = -h; dx <= h; ++dx, ++out, x += G(0, 0), y += G(1, 0))
        *out = Bilinear(data, step, x, y);
    }
    return;
  }
  for (int dy = -h; dy <= h; ++dy) {
    double x = G(0, 2) + G(0, 1) * dy - G(0, 0) * h, y = G(1, 2) + G(1, 1) * dy - G(1, 0) * h;
    double z = G(2, 2) + G(2, 1) * dy - G(2, 0) * h;
    for (int dx = -h; dx <= h; ++dx, ++out, x += G(0, 0), y += G(1, 0), z += G(2, 0)) {
      const double inv = 1.0 / z;
      *out = Bilinear(data, step, x * inv, y * inv);
    }
  }
}

/// sum of x^2 (== sum of y^2) over the (2h + 1)^2 grid.
double SumOfSquares(int h) {
  return (2 * h + 1) * h * (h + 1) * (2.0 * h + 1.0) / 3.0;
}

Eigen::Matrix3d Translation(const Eigen::Vector2d& uv, double scale) {
  Eigen::Matrix3d G;
  G << scale, 0.0, uv.x(), 0.0, scale, uv.y(), 0.0, 0.0, 1.0;
  return G;
}

/// Removes from a (2h + 1)^2 patch its mean and, with `ramp`, its least-squares linear ramp in x
/// and y (on the symmetric grid 1, x and y are orthogonal, so each is a separate projection).
void ProjectOut(int h, bool ramp, double* patch) {
  const int w = 2 * h + 1;
  double mean = 0.0, sx = 0.0, sy = 0.0;
  const double* v = patch;
  for (int y = -h; y <= h; ++y) {
    double row = 0.0, rx = 0.0;
    for (int x = -h; x <= h; ++x, ++v)
      row += *v, rx += *v * x;
    mean += row, sx += rx, sy += row * y;
  }
  const double sxx = SumOfSquares(h);
  mean /= static_cast<double>(w * w);
  const double ax = ramp ? sx / sxx : 0.0, ay = ramp ? sy / sxx : 0.0;
  for (int y = -h; y <= h; ++y) {
    const double offset = mean + ay * y;
    for (int x = -h; x <= h; ++x, ++patch)
      *patch -= offset + ax * x;
  }
}

/// Indices into d of the model's free parameters; returns their count.
int FreeParameters(WarpModel model, int* index) {
  switch (model) {
    case WarpModel::kHorizontal:
      index[0] = 4;
      return 1;
    case WarpModel::kTranslation:
      index[0] = 4, index[1] = 5;
      return 2;
    case WarpModel::kAffine:
      for (int k = 0; k < 6; ++k)
        index[k] = k;
      return 6;
    case WarpModel::kHomography:
      for (int k = 0; k < 8; ++k)
        index[k] = k;
      return 8;
  }
  return 0;
}

/// The free parameters' entries of the steepest-descent pixel (ix x, ix y, iy x, iy y, ix, iy,
/// -x r, -y r) with r = ix x + iy y (FreeParameters order).
template <int Np>
Eigen::Matrix<double, Np, 1> Raw(double ix, double iy, double x, double y) {
  Eigen::Matrix<double, Np, 1> s;
  if constexpr (Np == 1) {
    s << ix;
  } else if constexpr (Np == 2) {
    s << ix, iy;
  } else if constexpr (Np == 6) {
    s << ix * x, ix * y, iy * x, iy * y, ix, iy;
  } else {
    const double r = ix * x + iy * y;
    s << ix * x, ix * y, iy * x, iy * y, ix, iy, -x * r, -y * r;
  }
  return s;
}

/// The raw images R from the gradients (divided by the template's norm), t->sd_t, t->c0..cy and
/// the projected normal matrix.
template <int Np>
Eigen::Matrix<double, Np, Np> Images(const double* gx, const double* gy, double inv, bool ramp,
                                     AlignBuffers* t) {
  using VectorN = Eigen::Matrix<double, Np, 1>;
  using MatrixN = Eigen::Matrix<double, Np, Np>;
  const int h = t->h;
  MatrixN H;
  VectorN sd_t = VectorN::Zero(), m0 = VectorN::Zero(), mx = VectorN::Zero(), my = VectorN::Zero();
  for (int y = -h, i = 0; y <= h; ++y) {
    VectorN row = VectorN::Zero();
    for (int x = -h; x <= h; ++x, ++i) {
      const VectorN s = Raw<Np>(gx[i] * inv, gy[i] * inv, x, y);
      Eigen::Map<VectorN>(t->sd.data() + static_cast<std::ptrdiff_t>(i) * Np) = s;
      sd_t += s * t->values[static_cast<std::size_t>(i)];
      row += s, mx += s * x;
    }
    m0 += row, my += row * y;
  }
  const Eigen::Map<const Eigen::Matrix<double, Np, Eigen::Dynamic>> R(t->sd.data(), Np, t->n);
  H.noalias() = R * R.transpose();
  const double sxx = SumOfSquares(h);
  const VectorN c0 = m0 / t->n;
  H -= m0 * c0.transpose();
  t->c0.setZero(), t->cx.setZero(), t->cy.setZero(), t->sd_t.setZero();
  t->c0.head<Np>() = c0;
  t->sd_t.head<Np>() = sd_t;  // T is projected: S^T T = R^T T
  if (ramp) {
    const VectorN cx = mx / sxx, cy = my / sxx;
    H -= mx * cx.transpose() + my * cy.transpose();
    t->cx.head<Np>() = cx;
    t->cy.head<Np>() = cy;
  }
  return H;
}

/// Builds the template from a patch one pixel larger; false for a flat or degenerate one.
bool MakeTemplate(const cv::Mat& ref, const Eigen::Vector2d& uv, const AlignOptions& options,
                  AlignBuffers* t) {
  const int h = options.half_window, w = 2 * h + 1, wb = w + 2;
  t->h = h, t->n = w * w;
  t->params = FreeParameters(options.model, t->index);
  const int n = t->n, np = t->params;
  t->big.resize(static_cast<std::size_t>(wb * wb));
  t->values.resize(static_cast<std::size_t>(n));
  t->grad.resize(static_cast<std::size_t>(2 * n));
  t->sd.resize(static_cast<std::size_t>(np * n));
  t->patch.resize(static_cast<std::size_t>(n));
  Sample(ref, Translation(uv, 1.0), h + 1, t->big.data());
  const double* big = t->big.data();
  double* gx = t->grad.data();
  double* gy = gx + n;
  double* values = t->values.data();
  for (int r = 1, i = 0; r + 1 < wb; ++r) {
    for (int c = 1; c + 1 < wb; ++c, ++i) {
      const int j = r * wb + c;
      values[i] = big[j];
      gx[i] = 0.5 * (big[j + 1] - big[j - 1]);
      gy[i] = 0.5 * (big[j + wb] - big[j - wb]);
    }
  }
  ProjectOut(h, options.remove_ramp, values);
  double norm = 0.0;
  for (int i = 0; i < n; ++i)
    norm += values[i] * values[i];
  norm = std::sqrt(norm);
  if (norm < 1e-6 * n) return false;
  const double inv = 1.0 / norm;
  for (int i = 0; i < n; ++i)
    values[i] *= inv;
  Matrix8 H = Matrix8::Zero();
  switch (np) {
    case 1:
      H.topLeftCorner<1, 1>() = Images<1>(gx, gy, inv, options.remove_ramp, t);
      break;
    case 2:
      H.topLeftCorner<2, 2>() = Images<2>(gx, gy, inv, options.remove_ramp, t);
      break;
    case 6:
      H.topLeftCorner<6, 6>() = Images<6>(gx, gy, inv, options.remove_ramp, t);
      break;
    default:
      H = Images<8>(gx, gy, inv, options.remove_ramp, t);
      break;
  }
  t->H_inv.setZero();
  switch (options.model) {
    case WarpModel::kHorizontal:
      if (!(H(0, 0) > 1e-9)) return false;
      t->H_inv(0, 0) = 1.0 / H(0, 0);
      return true;
    case WarpModel::kTranslation: {
      const Eigen::Matrix2d H2 = H.topLeftCorner<2, 2>();
      if (!(H2.determinant() > 1e-12)) return false;
      if (options.min_isotropy > 0.0) {
        // Eigenvalues of the symmetric 2x2: mean +- sqrt(((a - d) / 2)^2 + b^2).
        const double mean = 0.5 * (H2(0, 0) + H2(1, 1));
        const double half = std::hypot(0.5 * (H2(0, 0) - H2(1, 1)), H2(0, 1));
        if (!(mean - half >= options.min_isotropy * (mean + half))) return false;
      }
      t->H_inv.topLeftCorner<2, 2>() = H2.inverse();
      return true;
    }
    case WarpModel::kAffine: {
      const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(H.topLeftCorner<6, 6>());
      if (!(ldlt.vectorD().minCoeff() > 1e-9)) return false;
      t->H_inv.topLeftCorner<6, 6>() = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
      return true;
    }
    case WarpModel::kHomography: {
      const Eigen::LDLT<Matrix8> ldlt(H);
      if (!(ldlt.vectorD().minCoeff() > 1e-12)) return false;
      t->H_inv = ldlt.solve(Matrix8::Identity());
      return true;
    }
  }
  return false;
}

/// What an iteration needs of a raw current patch I: with N(I) = P I / |P I| its normalised
/// projection, S^T N(I) - S^T T (the gradient) and T^T N(I) (the correlation). S and T are
/// orthogonal to the projected directions, so S^T N(I) = S^T I / |P I| and T^T N(I) = T^T I /
/// |P I|, and |P I|^2 = |I|^2 minus the squared coefficients on those directions: one pass.
struct Moments {
  bool ok = false;  ///< the patch is not flat
  Vector8 g = Vector8::Zero();
  double ncc = -1.0;
};

template <int Np>
Moments Measure(const AlignBuffers& t, bool ramp, const double* patch) {
  using VectorN = Eigen::Matrix<double, Np, 1>;
  const int h = t.h, n = t.n;
  VectorN s_i = VectorN::Zero();
  double sum = 0.0, sum_x = 0.0, sum_y = 0.0, sum_sq = 0.0, t_i = 0.0;
  const double* sd = t.sd.data();
  const double* values = t.values.data();
  for (int y = -h, i = 0; y <= h; ++y) {
    double row = 0.0, row_x = 0.0;
    for (int x = -h; x <= h; ++x, ++i) {
      const double v = patch[i];
      row += v, row_x += v * x, sum_sq += v * v, t_i += values[i] * v;
      s_i += Eigen::Map<const VectorN>(sd + static_cast<std::ptrdiff_t>(i) * Np) * v;
    }
    sum += row, sum_x += row_x, sum_y += row * y;
  }
  double norm2 = sum_sq - sum * sum / n;
  if (ramp) norm2 -= (sum_x * sum_x + sum_y * sum_y) / SumOfSquares(h);
  Moments m;
  const double norm = std::sqrt(std::max(norm2, 0.0));
  if (norm < 1e-6 * n) return m;
  m.ok = true;
  s_i -= t.c0.head<Np>() * sum + t.cx.head<Np>() * sum_x + t.cy.head<Np>() * sum_y;
  m.g.head<Np>() = s_i / norm - t.sd_t.head<Np>();
  m.ncc = t_i / norm;
  return m;
}

Moments Measure(const AlignBuffers& t, bool ramp, const double* patch) {
  switch (t.params) {
    case 1:
      return Measure<1>(t, ramp, patch);
    case 2:
      return Measure<2>(t, ramp, patch);
    case 6:
      return Measure<6>(t, ramp, patch);
    default:
      return Measure<8>(t, ramp, patch);
  }
}

/// The increment d (all 8 entries) solving the normal equations of the free parameters.
Vector8 Increment(const AlignBuffers& t, const Vector8& g) {
  const Vector8 free = t.H_inv * g;
  Vector8 d = Vector8::Zero();
  for (int k = 0; k < t.params; ++k)
    d(t.index[k]) = free(k);
  return d;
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

}  // namespace

AlignScratch::AlignScratch() : buffers_(std::make_unique<AlignBuffers>()) {}
AlignScratch::~AlignScratch() = default;

std::optional<Eigen::Vector2d> AlignPatch(const cv::Mat& ref, const Eigen::Vector2d& ref_uv,
                                          const cv::Mat& cur, const Eigen::Vector2d& init_uv,
                                          const AlignOptions& options, AlignScratch* scratch) {
  const int h = options.half_window;
  if (!Inside(ref, Translation(ref_uv, 1.0), h + 1)) return std::nullopt;
  std::optional<AlignScratch> own;
  if (scratch == nullptr) scratch = &own.emplace();
  AlignBuffers& t = scratch->buffers();
  if (!MakeTemplate(ref, ref_uv, options, &t)) return std::nullopt;
  double* patch = t.patch.data();
  Eigen::Matrix3d G = Translation(init_uv, options.initial_scale);
  const double min_update2 = options.min_update_px * options.min_update_px;
  Eigen::Vector2d last_uv = init_uv;
  double ncc = -1.0;  // of the patch at G, once converged
  for (int it = 0; it < options.iterations; ++it) {
    if (!Inside(cur, G, h)) return std::nullopt;
    Sample(cur, G, h, patch);
    const Moments m = Measure(t, options.remove_ramp, patch);
    if (!m.ok) return std::nullopt;
    const Vector8 d = Increment(t, m.g);
    if (!Compose(d, &G)) return std::nullopt;
    const Eigen::Vector2d uv = Apply(G, 0.0, 0.0);
    if ((uv - init_uv).norm() > options.max_shift) return std::nullopt;
    if ((uv - last_uv).squaredNorm() < min_update2) {
      ncc = m.ncc;  // the last update moved the patch by a negligible amount
      break;
    }
    if (d.squaredNorm() < 1e-8) break;
    last_uv = uv;
  }
  if (ncc < -0.5) {
    if (!Inside(cur, G, h)) return std::nullopt;
    Sample(cur, G, h, patch);
    const Moments m = Measure(t, options.remove_ramp, patch);
    if (!m.ok) return std::nullopt;
    ncc = m.ncc;
  }
  if (ncc < options.min_ncc) return std::nullopt;
  return Apply(G, 0.0, 0.0);
}

}  // namespace furrow::frontend::internal

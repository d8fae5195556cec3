// Pairwise loop consistency and the incremental maximum clique (loop_consistency.hpp).
#include "furrow/slam/loop_consistency.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "furrow/core/errors.hpp"
#include "furrow/slam/loop_check.hpp"

namespace furrow::slam {
namespace {

/// Covariance of the frontend tangent (dp additive in the parent frame, dtheta a right
/// rotation; keyframe.hpp) of T as a left perturbation: the right perturbation is
/// (R^T dp, dtheta), and Exp(xi_r) on the right is Exp(Ad(T) xi_r) on the left.
Matrix6d LeftCovariance(const Pose& T, const Matrix6d& information) {
  Matrix6d J = Matrix6d::Identity();
  J.block<3, 3>(0, 0) = T.rotation().transpose();
  const Matrix6d A = T.Adjoint() * J;
  return A * CovarianceOf(information) * A.transpose();
}

Matrix6d Transformed(const Pose& T, const Matrix6d& cov) {
  const Matrix6d A = T.Adjoint();
  return A * cov * A.transpose();
}

void AddDrift(double path_m, const PipelineConfig& config, Matrix6d* cov) {
  const double sigma_t = config.consistency_drift_pct / 100.0 * path_m;
  const double sigma_r = config.consistency_drift_deg_per_100m * M_PI / 180.0 * path_m / 100.0;
  cov->diagonal().head<3>().array() += sigma_t * sigma_t;
  cov->diagonal().tail<3>().array() += sigma_r * sigma_r;
}

PreparedLoop Reversed(const PreparedLoop& l) {
  const Pose T_q_m = l.T_m_q.Inverse();
  return {l.query, l.match, T_q_m, Transformed(T_q_m, l.covariance)};
}

/// E = Z_a^-1 O(m_a -> m_b) Z_b O(q_b -> q_a); the left perturbations of the four factors
/// add up as xi_E = xi_1 + Ad(F_1) xi_2 + Ad(F_1 F_2) xi_3 + Ad(F_1 F_2 F_3) xi_4.
double CycleChi2(const OdometryPrefix& odometry, const PreparedLoop& a, const PreparedLoop& b,
                 const PipelineConfig& config) {
  OdometryPrefix::Stretch sm = odometry.Between(a.match, b.match);
  OdometryPrefix::Stretch sq = odometry.Between(b.query, a.query);
  AddDrift(sm.path_m, config, &sm.covariance);
  AddDrift(sq.path_m, config, &sq.covariance);
  Pose P = a.T_m_q.Inverse();
  Matrix6d S = Transformed(P, a.covariance);
  S += Transformed(P, sm.covariance);
  P = P * sm.T_a_b;
  S += Transformed(P, b.covariance);
  P = P * b.T_m_q;
  S += Transformed(P, sq.covariance);
  P = P * sq.T_a_b;
  const Vector6d e = P.Log();
  return e.dot(S.ldlt().solve(e));
}

using Bits = std::vector<std::uint64_t>;

bool Test(const Bits& b, std::size_t i) {
  return (b[i / 64] >> (i % 64)) & 1u;
}
void Set(Bits& b, std::size_t i) {
  b[i / 64] |= std::uint64_t{1} << (i % 64);
}
void Reset(Bits& b, std::size_t i) {
  b[i / 64] &= ~(std::uint64_t{1} << (i % 64));
}
bool None(const Bits& b) {
  return std::all_of(b.begin(), b.end(), [](std::uint64_t w) { return w == 0; });
}
std::size_t Count(const Bits& b) {
  std::size_t n = 0;
  for (const std::uint64_t w : b)
    n += static_cast<std::size_t>(__builtin_popcountll(w));
  return n;
}
std::size_t First(const Bits& b) {
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b[k] != 0) return k * 64 + static_cast<std::size_t>(__builtin_ctzll(b[k]));
  return b.size() * 64;
}
Bits And(const Bits& a, const Bits& b) {
  Bits out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    out[k] = a[k] & b[k];
  return out;
}
bool Subset(const Bits& a, const Bits& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if ((a[k] & ~b[k]) != 0) return false;
  return true;
}

/// Branch and bound for a clique of at least `need` nodes in a candidate set, with the greedy
/// colouring bound (Tomita's MCQ): colour classes are independent sets, so a set coloured with
/// k colours holds no clique larger than k. The first clique reaching `need` is kept, then only
/// larger ones.
struct CliqueSearch {
  const std::vector<Bits>& adjacency;
  long budget;
  std::size_t need;
  std::vector<std::size_t> current, best;

  void Expand(Bits candidates) {
    if (--budget < 0) return;
    std::vector<std::size_t> order, colour;
    Bits uncoloured = candidates;
    for (std::size_t k = 1; !None(uncoloured); ++k) {
      Bits q = uncoloured;
      while (!None(q)) {
        const std::size_t v = First(q);
        Reset(q, v);
        Reset(uncoloured, v);
        for (std::size_t w = 0; w < q.size(); ++w)
          q[w] &= ~adjacency[v][w];
        order.push_back(v);
        colour.push_back(k);
      }
    }
    for (std::size_t i = order.size(); i-- > 0;) {
      if (current.size() + colour[i] < need) return;
      const std::size_t v = order[i];
      current.push_back(v);
      const Bits next = And(candidates, adjacency[v]);
      if (None(next)) {
        if (current.size() >= need) {
          best = current;
          need = current.size() + 1;
        }
      } else {
        Expand(next);
      }
      current.pop_back();
      Reset(candidates, v);
      if (budget < 0) return;
    }
  }
};

}  // namespace

void OdometryPrefix::Add(std::int64_t id, int segment, const Pose& T_w_c,
                         const std::optional<frontend::OdometryEdge>& edge) {
  FURROW_CHECK(id == static_cast<std::int64_t>(segment_.size()), "keyframes must come in order");
  if (!edge) {
    T_w_k_.push_back(T_w_c);
    cumulative_.push_back(Matrix6d::Zero());
    path_m_.push_back(0.0);
    segment_.push_back(segment);
    return;
  }
  FURROW_CHECK(edge->prev_id == id - 1 && segment_.back() == segment,
               "an odometry edge must come from the previous keyframe of its segment");
  const Pose T = T_w_k_.back() * edge->T_prev_cur;
  cumulative_.push_back(
      cumulative_.back() +
      Transformed(T_w_k_.back(), LeftCovariance(edge->T_prev_cur, edge->information)));
  T_w_k_.push_back(T);
  path_m_.push_back(path_m_.back() + edge->T_prev_cur.translation().norm());
  segment_.push_back(segment);
}

OdometryPrefix::Stretch OdometryPrefix::Between(std::int64_t a, std::int64_t b) const {
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  FURROW_CHECK(ia < size() && ib < size() && segment_[ia] == segment_[ib],
               "an odometry stretch must lie in one segment");
  Stretch s;
  const Pose T_a_w = T_w_k_[ia].Inverse();
  s.T_a_b = T_a_w * T_w_k_[ib];
  // xi_b - xi_a sums the edges strictly after the earlier keyframe (both orders).
  const Matrix6d diff =
      a < b ? cumulative_[ib] - cumulative_[ia] : cumulative_[ia] - cumulative_[ib];
  s.covariance = Transformed(T_a_w, diff);
  s.path_m = std::abs(path_m_[ib] - path_m_[ia]);
  return s;
}

PreparedLoop Prepare(const LoopMeasurement& loop) {
  return {loop.match, loop.query, loop.T_m_q, LeftCovariance(loop.T_m_q, loop.information)};
}

std::optional<double> PairwiseChi2(const OdometryPrefix& odometry, const PreparedLoop& a,
                                   const PreparedLoop& b, const PipelineConfig& config) {
  const auto testable = [&](const PreparedLoop& x, const PreparedLoop& y) {
    return odometry.Segment(x.match) == odometry.Segment(y.match) &&
           odometry.Segment(x.query) == odometry.Segment(y.query);
  };
  if (testable(a, b)) return CycleChi2(odometry, a, b, config);
  const PreparedLoop rb = Reversed(b);
  if (testable(a, rb)) return CycleChi2(odometry, a, rb, config);
  return std::nullopt;
}

void ConsistencyGraph::Add(const std::vector<bool>& consistent, double score) {
  const std::size_t n = adjacency_.size();
  FURROW_CHECK(consistent.size() >= n, "consistency with every earlier loop is needed");
  const std::size_t words = (n + 1 + 63) / 64;
  for (Bits& row : adjacency_)
    row.resize(words, 0);
  kept_.resize(words, 0);
  // Headroom for 512 more nodes: rows made at different times grow at different times, so no
  // single new loop pays for reallocating every row.
  Bits row;
  row.reserve(words + 8);
  row.assign(words, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!consistent[i]) continue;
    Set(row, i);
    Set(adjacency_[i], n);
    ++degree_[i];
  }
  adjacency_.push_back(row);
  degree_.push_back(Count(row));
  score_.push_back(std::isfinite(score) ? score : 0.0);

  if (Subset(kept_, row)) {  // the maximum grows by one at most: this is it
    Set(kept_, n);
    ++kept_size_;
    return;
  }
  // A greedy clique first (candidates by decreasing degree, O(n) words), then branch and bound
  // for a larger one within the budget.
  CliqueSearch search{adjacency_, max_expansions_, kept_size_ > 0 ? kept_size_ - 1 : 0, {}, {}};
  const std::vector<std::size_t> greedy = GreedyClique(row);
  if (greedy.size() >= search.need) {
    search.best = greedy;
    search.need = greedy.size() + 1;
  }
  search.Expand(row);
  if (search.best.empty() && kept_size_ > 1) return;
  Bits challenger(words, 0);
  Set(challenger, n);
  for (const std::size_t v : search.best)
    Set(challenger, v);
  const std::size_t size = Count(challenger);
  if (size > kept_size_ || (size == kept_size_ && Score(challenger) < Score(kept_))) {
    kept_ = challenger;
    kept_size_ = size;
  }
}

std::vector<std::size_t> ConsistencyGraph::GreedyClique(const Bits& candidates) const {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < adjacency_.size(); ++i)
    if (Test(candidates, i)) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [this](std::size_t a, std::size_t b) { return degree_[a] > degree_[b]; });
  std::vector<std::size_t> clique;
  Bits open = candidates;
  for (const std::size_t v : order) {
    if (!Test(open, v)) continue;
    clique.push_back(v);
    for (std::size_t w = 0; w < open.size(); ++w)
      open[w] &= adjacency_[v][w];
  }
  return clique;
}

double ConsistencyGraph::Score(const Bits& set) const {
  double s = 0.0;
  for (std::size_t i = 0; i < score_.size(); ++i)
    if (Test(set, i)) s += score_[i];
  return s;
}

bool ConsistencyGraph::Kept(std::size_t node) const {
  return node < adjacency_.size() && Test(kept_, node);
}

std::vector<std::size_t> ConsistencyGraph::KeptNodes() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < adjacency_.size(); ++i)
    if (Test(kept_, i)) out.push_back(i);
  return out;
}

std::size_t ConsistencyGraph::KeptNeighbours(std::size_t node) const {
  return Count(And(kept_, adjacency_.at(node)));
}

LoopCheck CheckLoop(const OdometryPrefix& odometry, const LoopMeasurement& loop,
                    const PipelineConfig& config) {
  const OdometryPrefix::Stretch s = odometry.Between(loop.match, loop.query);
  // Left perturbation xi = Ad(T) J delta of the frontend tangent delta (LeftCovariance).
  Matrix6d J = Matrix6d::Identity();
  J.block<3, 3>(0, 0) = s.T_a_b.rotation().transpose();
  const Matrix6d A = (s.T_a_b.Adjoint() * J).inverse();
  LoopCheck out;
  out.error = frontend::TangentError(s.T_a_b, loop.T_m_q);
  out.correction_m = out.error.head<3>().norm();
  out.correction_deg = out.error.tail<3>().norm() * 180.0 / M_PI;
  out.path_m = s.path_m;
  out.covariance = A * s.covariance * A.transpose() + CovarianceOf(loop.information);
  out.chi2 = DriftChi2(out, config.drift_allowance_pct, config.drift_allowance_deg_per_100m);
  return out;
}

DriftAllowance ObservedDrift(const std::vector<const LoopCheck*>& kept,
                             const PipelineConfig& config) {
  std::vector<double> t_pct, r_deg;
  for (const LoopCheck* c : kept) {
    if (c == nullptr || !(c->path_m > 0.0)) continue;
    t_pct.push_back(100.0 * c->correction_m / c->path_m);
    r_deg.push_back(100.0 * c->correction_deg / c->path_m);
  }
  DriftAllowance out{config.drift_allowance_pct, config.drift_allowance_deg_per_100m, 0.0, 0.0};
  if (t_pct.empty()) return out;
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  out.observed_pct = median(t_pct);
  out.observed_deg_per_100m = median(r_deg);
  out.pct = std::max(out.pct, config.drift_inflation * out.observed_pct);
  out.deg_per_100m = std::max(out.deg_per_100m, config.drift_inflation * out.observed_deg_per_100m);
  return out;
}

}  // namespace furrow::slam

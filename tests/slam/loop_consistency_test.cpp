// Unit tests of loop acceptance by pairwise consistency (furrow/slam/loop_consistency.hpp): the
// cumulative odometry against the composed one, the cycle test of two loops (one that closes,
// one a crop row off, on drifted odometry), and the incremental clique on hand-built graphs
// (competing groups, ties, growth) and on random ones against brute force.
#include <gtest/gtest.h>

#include <random>

#include "furrow/slam/loop_check.hpp"
#include "furrow/slam/loop_consistency.hpp"

namespace furrow::slam {
namespace {

constexpr double kSigmaT = 0.005, kSigmaR = 0.0005;  // per edge: 5 mm, 0.03 deg

Matrix6d Information(double sigma_t, double sigma_r) {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal().head<3>().setConstant(1.0 / (sigma_t * sigma_t));
  info.diagonal().tail<3>().setConstant(1.0 / (sigma_r * sigma_r));
  return info;
}

/// Laps of a circle of 100 m (200 keyframes 0.5 m apart, turning about the camera's y axis, so
/// keyframe k + 200 revisits k): the true poses, and the odometry edges measured from them with
/// noise and a systematic yaw bias per edge (drift).
struct Drive {
  std::vector<Pose> truth;
  std::vector<std::optional<frontend::OdometryEdge>> edges;
  OdometryPrefix prefix;
};

Drive MakeDrive(int n, double yaw_bias_rad, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Drive d;
  const Pose step =
      Pose::Exp((Vector6d() << 0.0, 0.0, 0.5, 0.0, 2.0 * M_PI / 200.0, 0.0).finished());
  d.truth.push_back(Pose::Identity());
  d.edges.emplace_back();
  d.prefix.Add(0, 0, Pose::Identity(), std::nullopt);
  Pose odo;
  for (int k = 1; k <= n; ++k) {
    d.truth.push_back(d.truth.back() * step);
    Vector6d xi;
    for (int i = 0; i < 6; ++i)
      xi(i) = (i < 3 ? kSigmaT : kSigmaR) * noise(rng);
    xi(4) += yaw_bias_rad;
    frontend::OdometryEdge e;
    e.prev_id = k - 1;
    e.cur_id = k;
    e.T_prev_cur = step * Pose::Exp(xi);
    e.information = Information(kSigmaT, kSigmaR);
    odo = odo * e.T_prev_cur;
    d.prefix.Add(k, 0, odo, e);
    d.edges.push_back(e);
  }
  return d;
}

LoopMeasurement TrueLoop(const Drive& d, std::int64_t m, std::int64_t q) {
  return {m, q, d.truth[m].Inverse() * d.truth[q], Information(0.01, 0.002)};
}

/// The loop one crop row to the side: T_m_q displaced along the match camera's x.
LoopMeasurement Aliased(LoopMeasurement l, double side_m) {
  l.T_m_q = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(side_m, 0, 0)) * l.T_m_q;
  return l;
}

TEST(OdometryPrefix, StretchIsTheComposedOdometryWithItsCovariance) {
  const Drive d = MakeDrive(60, 0.0, 1);
  for (const auto& [a, b] : {std::pair<int, int>{3, 31}, {0, 40}, {12, 13}}) {
    const OdometryPrefix::Stretch s = d.prefix.Between(a, b);
    const auto [T, cov] = ComposeOdometry(d.edges, a, b);
    EXPECT_LT((s.T_a_b.translation() - T.translation()).norm(), 1e-9);
    EXPECT_LT((s.T_a_b.Inverse() * T).AngleRad(), 1e-9);
    EXPECT_NEAR(s.path_m, 0.5 * (b - a), 0.02 * (b - a));
    // ComposeOdometry's tangent (dp additive, dtheta on the right) as a left perturbation.
    Matrix6d J = Matrix6d::Identity();
    J.block<3, 3>(0, 0) = T.rotation().transpose();
    const Matrix6d left = T.Adjoint() * J * cov * J.transpose() * T.Adjoint().transpose();
    EXPECT_LT((left - s.covariance).norm(), 1e-3 * left.norm()) << a << " -> " << b;
  }
  // The O(1) odometry check is the composed one.
  const LoopMeasurement loop{4, 50, d.truth[4].Inverse() * d.truth[50], Information(0.01, 0.002)};
  const PipelineConfig config;
  const LoopCheck fast = CheckLoop(d.prefix, loop, config);
  const LoopCheck slow =
      CheckLoopWithOdometry(d.edges, 4, 50, loop.T_m_q, loop.information, config);
  EXPECT_NEAR(fast.chi2, slow.chi2, 1e-3 * slow.chi2);
  EXPECT_NEAR(fast.correction_m, slow.correction_m, 1e-9);
  EXPECT_NEAR(fast.path_m, slow.path_m, 1e-9);
  // Either order gives the same stretch, inverted.
  const OdometryPrefix::Stretch fwd = d.prefix.Between(5, 20), back = d.prefix.Between(20, 5);
  EXPECT_LT((fwd.T_a_b * back.T_a_b).translation().norm(), 1e-9);
  EXPECT_EQ(back.path_m, fwd.path_m);
}

TEST(PairwiseChi2, ACycleThatClosesPassesOneCropRowOffFailsEvenOnDriftedOdometry) {
  // 4.2 deg/100 m of yaw drift, like the log (1.3 %, 4.2 deg/100 m).
  const Drive d = MakeDrive(240, 0.021 * M_PI / 180.0, 2);
  const PipelineConfig config;
  const LoopMeasurement a = TrueLoop(d, 10, 210), b = TrueLoop(d, 12, 212);
  const std::optional<double> ok = PairwiseChi2(d.prefix, a, b, config);
  ASSERT_TRUE(ok);
  EXPECT_LT(*ok, config.consistency_chi2);
  // The odometry check of each alone fails: the odometry has drifted over the 100 m between.
  const LoopCheck check =
      CheckLoopWithOdometry(d.edges, a.match, a.query, a.T_m_q, a.information, config);
  EXPECT_GT(check.chi2, config.odometry_chi2);
  EXPECT_GT(check.correction_m, 0.5);
  // ... while an aliased twin of b is inconsistent with a, and so is one of a with b.
  const std::optional<double> off = PairwiseChi2(d.prefix, a, Aliased(b, 0.75), config);
  ASSERT_TRUE(off);
  EXPECT_GT(*off, 10.0 * config.consistency_chi2);
  EXPECT_GT(*PairwiseChi2(d.prefix, Aliased(a, -0.75), b, config), config.consistency_chi2);
  // Two false loops of one aliased event agree with each other.
  EXPECT_LT(*PairwiseChi2(d.prefix, Aliased(a, 0.75), Aliased(b, 0.75), config),
            config.consistency_chi2);
  // The test is symmetric.
  EXPECT_NEAR(*PairwiseChi2(d.prefix, b, a, config), *ok, 0.05 * (1.0 + *ok));
}

TEST(PairwiseChi2, LoopsInOtherSegmentsCannotBeTested) {
  Drive d = MakeDrive(10, 0.0, 3);
  d.prefix.Add(11, 1, Pose::Identity(), std::nullopt);  // a new segment
  d.prefix.Add(12, 1, Pose::Identity(), std::nullopt);
  const PipelineConfig config;
  const LoopMeasurement within{1, 9, Pose::Identity(), Information(0.01, 0.002)};
  const LoopMeasurement across{2, 11, Pose::Identity(), Information(0.01, 0.002)};
  EXPECT_FALSE(PairwiseChi2(d.prefix, within, across, config));
  // Two loops joining the same two segments form a cycle (either orientation).
  const LoopMeasurement across2{3, 12, Pose::Identity(), Information(0.01, 0.002)};
  EXPECT_TRUE(PairwiseChi2(d.prefix, across, across2, config));
  const LoopMeasurement reversed{12, 3, Pose::Identity(), Information(0.01, 0.002)};
  EXPECT_TRUE(PairwiseChi2(d.prefix, across, reversed, config));
}

/// Adds node n consistent exactly with the listed earlier nodes.
void AddNode(ConsistencyGraph* g, const std::vector<std::size_t>& with, double score = 0.0) {
  std::vector<bool> row(g->size(), false);
  for (const std::size_t i : with)
    row[i] = true;
  g->Add(row, score);
}

TEST(ConsistencyGraph, TheLargerOfTwoCompetingGroupsIsKeptAndTheKeptSetCanSwitch) {
  ConsistencyGraph g;
  AddNode(&g, {});         // 0: group A
  AddNode(&g, {0});        // 1: A
  AddNode(&g, {});         // 2: group B, against A
  AddNode(&g, {0, 1});     // 3: A
  AddNode(&g, {2});        // 4: B
  AddNode(&g, {0, 1, 3});  // 5: A
  EXPECT_EQ(g.KeptNodes(), (std::vector<std::size_t>{0, 1, 3, 5}));
  EXPECT_EQ(g.KeptNeighbours(2), 0u);
  EXPECT_EQ(g.KeptNeighbours(4), 0u);
  // B grows past A: the kept set switches.
  AddNode(&g, {2, 4});        // 6
  AddNode(&g, {2, 4, 6});     // 7
  AddNode(&g, {2, 4, 6, 7});  // 8
  EXPECT_EQ(g.KeptNodes(), (std::vector<std::size_t>{2, 4, 6, 7, 8}));
  // A node consistent with both groups joins the kept one.
  AddNode(&g, {0, 1, 2, 3, 4, 5, 6, 7, 8});
  EXPECT_EQ(g.KeptSize(), 6u);
  EXPECT_TRUE(g.Kept(9));
}

TEST(ConsistencyGraph, ATieGoesToTheGroupThatAgreesBetterWithTheOdometry) {
  for (const bool true_first : {true, false}) {
    ConsistencyGraph g;
    // True loops score 1 (odometry chi2), their aliased twins 50; twins agree with each other.
    const double first = true_first ? 1.0 : 50.0, second = true_first ? 50.0 : 1.0;
    AddNode(&g, {}, first);       // 0
    AddNode(&g, {}, second);      // 1
    AddNode(&g, {0}, first);      // 2
    AddNode(&g, {1}, second);     // 3
    AddNode(&g, {0, 2}, first);   // 4
    AddNode(&g, {1, 3}, second);  // 5
    const std::vector<std::size_t> truth =
        true_first ? std::vector<std::size_t>{0, 2, 4} : std::vector<std::size_t>{1, 3, 5};
    EXPECT_EQ(g.KeptNodes(), truth) << (true_first ? "true loops first" : "false loops first");
  }
}

/// Largest clique by enumerating every subset (small n).
std::size_t BruteForce(const std::vector<std::vector<bool>>& adj) {
  const std::size_t n = adj.size();
  std::size_t best = 0;
  for (std::uint32_t mask = 1; mask < (1u << n); ++mask) {
    bool clique = true;
    for (std::size_t i = 0; i < n && clique; ++i)
      for (std::size_t j = i + 1; j < n && clique; ++j)
        if ((mask >> i & 1u) && (mask >> j & 1u) && !adj[i][j]) clique = false;
    if (clique) best = std::max(best, static_cast<std::size_t>(__builtin_popcount(mask)));
  }
  return best;
}

TEST(ConsistencyGraph, IncrementalWithEnoughBudgetKeepsAMaximumCliqueOfRandomGraphs) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 12 + trial % 4;
    std::bernoulli_distribution edge(trial % 2 ? 0.5 : 0.8);
    std::vector<std::vector<bool>> adj(n, std::vector<bool>(n, false));
    ConsistencyGraph g(1000000);  // a budget the search never runs out of: exact
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<bool> row(i);
      for (std::size_t j = 0; j < i; ++j)
        row[j] = adj[i][j] = adj[j][i] = edge(rng);
      g.Add(row, 0.0);
      // The kept set is a clique of the graph so far, as large as the largest.
      const std::vector<std::size_t> kept = g.KeptNodes();
      for (const std::size_t a : kept)
        for (const std::size_t b : kept)
          if (a != b) {
            ASSERT_TRUE(adj[a][b]) << "trial " << trial;
          }
      std::vector<std::vector<bool>> sub(i + 1);
      for (std::size_t a = 0; a <= i; ++a)
        sub[a].assign(adj[a].begin(), adj[a].begin() + static_cast<std::ptrdiff_t>(i + 1));
      ASSERT_EQ(kept.size(), BruteForce(sub)) << "trial " << trial << ", node " << i;
    }
  }
}

TEST(ObservedDrift, TheAllowanceFollowsTheKeptLoopsDrift) {
  PipelineConfig config;
  LoopCheck a, b, c;
  a.path_m = b.path_m = c.path_m = 100.0;
  a.correction_m = 1.2;
  b.correction_m = 1.4;
  c.correction_m = 9.0;  // one outlier does not move the median
  a.correction_deg = b.correction_deg = c.correction_deg = 4.0;
  const DriftAllowance drift = ObservedDrift({&a, &b, &c}, config);
  EXPECT_NEAR(drift.observed_pct, 1.4, 1e-12);
  EXPECT_NEAR(drift.pct, config.drift_inflation * 1.4, 1e-12);
  EXPECT_NEAR(drift.deg_per_100m, config.drift_inflation * 4.0, 1e-12);
  // No loop to learn from: the configured minimum.
  const DriftAllowance none = ObservedDrift({}, config);
  EXPECT_EQ(none.pct, config.drift_allowance_pct);
  EXPECT_EQ(none.deg_per_100m, config.drift_allowance_deg_per_100m);
}

}  // namespace
}  // namespace furrow::slam

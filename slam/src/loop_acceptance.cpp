// The pipeline's loop decision (loop_acceptance.hpp).
#include "furrow/slam/loop_acceptance.hpp"

#include <algorithm>

namespace furrow::slam {

LoopAcceptance::LoopAcceptance(const PipelineConfig& config)
    : config_(config), graph_(config.max_clique_expansions) {
  drift_ = ObservedDrift({}, config_);
}

void LoopAcceptance::AddKeyframe(std::int64_t id, int segment, const Pose& T_w_c,
                                 const std::optional<frontend::OdometryEdge>& edge) {
  prefix_.Add(id, segment, T_w_c, edge);
}

std::size_t LoopAcceptance::AddLoop(const LoopMeasurement& loop) {
  LoopState state;
  if (prefix_.Segment(loop.match) == prefix_.Segment(loop.query)) {
    state.check = CheckLoop(prefix_, loop, config_);
  }
  const PreparedLoop prepared = Prepare(loop);
  std::vector<bool> consistent(measurements_.size());
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const std::optional<double> chi2 = PairwiseChi2(prefix_, measurements_[i], prepared, config_);
    consistent[i] = !chi2 || *chi2 <= config_.consistency_chi2;
  }
  graph_.Add(consistent, state.check ? state.check->chi2 : 0.0);
  measurements_.push_back(prepared);
  states_.push_back(std::move(state));
  return states_.size() - 1;
}

void LoopAcceptance::Decide() {
  std::vector<const LoopCheck*> kept;
  for (std::size_t i = 0; i < states_.size(); ++i)
    if (graph_.Kept(i) && states_[i].check) kept.push_back(&*states_[i].check);
  drift_ = ObservedDrift(kept, config_);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    LoopState& s = states_[i];
    s.kept_neighbours = graph_.KeptNeighbours(i);
    if (s.check) s.chi2 = DriftChi2(*s.check, drift_.pct, drift_.deg_per_100m);
    if (!graph_.Kept(i)) {
      s.verdict = Verdict::kInconsistent;
    } else if (s.check && !(s.chi2 <= config_.odometry_chi2)) {
      s.verdict = Verdict::kOffDrift;
    } else {
      s.verdict = Verdict::kKept;
    }
  }
  // Rule 5: the median kept loop's chi-square under the propagated odometry covariance alone
  // brought to its mean, 6 (6 dof), when the kept loops show more than the minimum drift.
  odometry_scale_ = 1.0;
  if (drift_.observed_pct > config_.drift_allowance_pct ||
      drift_.observed_deg_per_100m > config_.drift_allowance_deg_per_100m) {
    std::vector<double> chi2;
    for (const LoopCheck* c : kept)
      chi2.push_back(DriftChi2(*c, 0.0, 0.0));
    const auto mid = chi2.begin() + static_cast<std::ptrdiff_t>(chi2.size() / 2);
    std::nth_element(chi2.begin(), mid, chi2.end());
    odometry_scale_ = std::min(1.0, 6.0 / *mid);
  }
}

}  // namespace furrow::slam

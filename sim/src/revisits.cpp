// Revisit counting on a ground-truth trajectory (declared in simulator.hpp).
//
// Poses are subsampled every ~0.5 s. A pair (a, b), a earlier, is a revisit when b revisits a the
// same or the opposite way (furrow::ClassifyRevisit, distances in the horizontal plane). Revisit
// pairs that touch in the (a, b) grid (8-neighbourhood) form one event: a stretch of the path
// driven again over one earlier stretch.
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "furrow/core/revisit.hpp"
#include "furrow/sim/simulator.hpp"

namespace furrow::sim {
namespace {

struct Event {
  double first_s, last_s;  // query times
  int same = 0, opposite = 0;
};

/// Poses every ~0.5 s and their times.
struct Samples {
  std::vector<Pose> T_w_c;
  std::vector<double> t;
};

Samples Subsample(const Trajectory& T_w_c) {
  Samples s;
  const double dt = (T_w_c.back().t_s - T_w_c.front().t_s) / static_cast<double>(T_w_c.size() - 1);
  const std::size_t step =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.5 / dt)));
  for (std::size_t i = 0; i < T_w_c.size(); i += step) {
    s.T_w_c.push_back(T_w_c[i].pose);
    s.t.push_back(T_w_c[i].t_s);
  }
  return s;
}

/// The connected revisit pairs around (a, b), marked in `seen`; kind(i, j) is +1 for a
/// same-direction revisit pair, -1 opposite, 0 none.
template <class Kind>
Event FloodFill(int a, int b, const Kind& kind, const std::vector<double>& t,
                std::set<std::pair<int, int>>* seen) {
  Event e{t[static_cast<std::size_t>(b)], t[static_cast<std::size_t>(b)]};
  std::vector<std::pair<int, int>> stack{{a, b}};
  seen->insert({a, b});
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    (kind(i, j) > 0 ? e.same : e.opposite)++;
    e.first_s = std::min(e.first_s, t[static_cast<std::size_t>(j)]);
    e.last_s = std::max(e.last_s, t[static_cast<std::size_t>(j)]);
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if (kind(i + di, j + dj) != 0 && seen->insert({i + di, j + dj}).second) {
          stack.push_back({i + di, j + dj});
        }
      }
    }
  }
  return e;
}

}  // namespace

RevisitStats CountRevisits(const Trajectory& T_w_c, double radius_m, double min_gap_s,
                           double max_angle_deg) {
  RevisitStats stats;
  if (T_w_c.size() < 2) return stats;
  const Samples s = Subsample(T_w_c);
  const RevisitCriteria criteria{radius_m, min_gap_s, max_angle_deg, /*horizontal=*/true};
  const int n = static_cast<int>(s.t.size());
  auto kind = [&](int a, int b) {
    if (a < 0 || b >= n || a >= b) return 0;
    const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
    const Revisit r = ClassifyRevisit(s.t[i], s.T_w_c[i], s.t[j], s.T_w_c[j], criteria);
    return r == Revisit::kSameWay ? 1 : (r == Revisit::kOppositeWay ? -1 : 0);
  };
  std::set<std::pair<int, int>> seen;
  for (int b = 0; b < n; ++b) {
    for (int a = 0; a < b; ++a) {
      if (kind(a, b) == 0 || seen.count({a, b})) continue;
      const Event e = FloodFill(a, b, kind, s.t, &seen);
      if (e.last_s - e.first_s < 1.0) continue;  // a touch, not a stretch
      ++stats.events;
      (e.same >= e.opposite ? stats.same_direction : stats.opposite_direction)++;
    }
  }
  return stats;
}

}  // namespace furrow::sim

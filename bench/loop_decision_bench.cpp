// Loop decision benchmark (slam/loop_acceptance.hpp): the time to decide on a new verified loop
// (odometry check, consistency with every earlier loop, kept-set update, drift evidence) as the
// loops grow to --loops (default 1000), on one core. A synthetic circuit of 100 m laps
// (200 keyframes 0.5 m apart) with 1.3 %-like yaw drift; every keyframe after the first lap
// closes a loop to the first lap, and every --alias-every-th (default 4) also gets an aliased
// twin one crop row (0.75 m) to the side, so that the clique search runs too. Prints the median,
// p95 and max decision time around --loops loops (thread CPU time; wall time too), and how many
// loops and twins were kept.
//   build/bench/furrow_loop_decision_bench [--loops N] [--alias-every K]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <vector>

#include "furrow/core/stopwatch.hpp"
#include "furrow/slam/loop_acceptance.hpp"

namespace {

using furrow::Matrix6d;
using furrow::Pose;
using furrow::Vector6d;

Matrix6d Information(double sigma_t, double sigma_r) {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal().head<3>().setConstant(1.0 / (sigma_t * sigma_t));
  info.diagonal().tail<3>().setConstant(1.0 / (sigma_r * sigma_r));
  return info;
}

/// CPU time of this thread, ms: the figure holds on a shared machine.
double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  int loops = 1000, alias_every = 4;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--loops") == 0) loops = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--alias-every") == 0) alias_every = std::atoi(argv[i + 1]);
  }
  if (loops < 10 || alias_every < 1) {
    std::fprintf(stderr, "usage: %s [--loops N >= 10] [--alias-every K >= 1]\n", argv[0]);
    return 2;
  }
  constexpr int kLap = 200;
  const int keyframes = kLap + loops + loops / 10 + 1;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Pose step =
      Pose::Exp((Vector6d() << 0.0, 0.0, 0.5, 0.0, 2.0 * M_PI / kLap, 0.0).finished());
  std::vector<Pose> truth{Pose::Identity()};
  furrow::slam::LoopAcceptance acceptance{furrow::slam::PipelineConfig{}};
  acceptance.AddKeyframe(0, 0, Pose::Identity(), std::nullopt);
  Pose odometry;
  for (int k = 1; k < keyframes; ++k) {
    truth.push_back(truth.back() * step);
    Vector6d xi;
    for (int i = 0; i < 6; ++i)
      xi(i) = (i < 3 ? 0.005 : 0.0005) * noise(rng);
    xi(4) += 0.021 * M_PI / 180.0;  // 4.2 deg/100 m
    furrow::frontend::OdometryEdge e;
    e.prev_id = k - 1;
    e.cur_id = k;
    e.T_prev_cur = step * Pose::Exp(xi);
    e.information = Information(0.005, 0.0005);
    odometry = odometry * e.T_prev_cur;
    acceptance.AddKeyframe(k, 0, odometry, e);
  }
  std::vector<double> ms_at, wall_at;  // decision times with n in [0.95, 1.05] x loops
  int added = 0, twins = 0;
  double twin_ms = 0.0;  // slowest decision on a twin (the clique search runs)
  std::vector<bool> is_twin;
  for (int q = kLap; added < static_cast<int>(1.05 * loops) && q < keyframes; ++q) {
    const std::int64_t m = q % kLap;
    furrow::slam::LoopMeasurement loop{m, q, truth[m].Inverse() * truth[q],
                                       Information(0.01, 0.002)};
    for (int copy = 0; copy < (q % alias_every == 0 ? 2 : 1); ++copy) {
      if (copy == 1) {
        loop.T_m_q = Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.75, 0, 0)) * loop.T_m_q;
        ++twins;
      }
      const furrow::Stopwatch watch;
      const double cpu0 = CpuMs();
      acceptance.AddLoop(loop);
      acceptance.Decide();
      const double ms = CpuMs() - cpu0;
      const double wall_ms = watch.ElapsedMs();
      ++added;
      is_twin.push_back(copy == 1);
      if (added >= 0.95 * loops) ms_at.push_back(ms);
      if (added >= 0.95 * loops) wall_at.push_back(wall_ms);
      if (added >= 0.95 * loops && copy == 1) twin_ms = std::max(twin_ms, ms);
    }
  }
  int kept = 0, twins_kept = 0;
  for (std::size_t i = 0; i < acceptance.loops().size(); ++i) {
    const bool k = acceptance.loops()[i].verdict == furrow::slam::LoopAcceptance::Verdict::kKept;
    kept += k;
    twins_kept += k && is_twin[i];
  }
  std::printf(
      "loop decision at %d loops (%d..%d), thread CPU time: median %.3f ms, p95 %.3f ms, max "
      "%.3f ms (target 5 ms); slowest on an aliased twin %.3f ms\n",
      loops, static_cast<int>(0.95 * loops), added, Quantile(ms_at, 0.5), Quantile(ms_at, 0.95),
      Quantile(ms_at, 1.0), twin_ms);
  std::printf("  wall time: median %.3f ms, p95 %.3f ms, max %.3f ms\n", Quantile(wall_at, 0.5),
              Quantile(wall_at, 0.95), Quantile(wall_at, 1.0));
  std::printf("kept %d of %d loops; aliased twins kept %d of %d; drift seen %.2f %%\n", kept, added,
              twins_kept, twins, acceptance.drift().observed_pct);
  return 0;
}

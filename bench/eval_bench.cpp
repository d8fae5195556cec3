// furrow_eval_bench: time of one full evaluation (association by index, SE(3) alignment, ATE,
// RPE, KITTI drift) of KITTI 00's ORB-SLAM estimate against the ground truth (4541 poses), read
// from ../shared/data when present; otherwise of a synthetic 4541-pose, 3.7 km trajectory.
// Prints the median and best of 20 runs in milliseconds. Run from the repository root.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

#include "furrow/core/statistics.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "furrow/eval/eval.hpp"

namespace {

constexpr const char* kGt = "../shared/data/trajectories/kitti00/KITTI_00_gt.txt";
constexpr const char* kOrb = "../shared/data/trajectories/kitti00/KITTI_00_ORB.txt";
constexpr std::size_t kPoses = 4541;
constexpr int kRuns = 20;

// An ellipse of about 3.7 km and a copy with noise, so that every metric has work to do.
void Synthetic(furrow::Trajectory* ref, furrow::Trajectory* est) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t i = 0; i < kPoses; ++i) {
    const double u = 2.0 * M_PI * static_cast<double>(i) / kPoses;
    const Eigen::Vector3d p(700.0 * std::cos(u), 0.0, 480.0 * std::sin(u));
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-u, Eigen::Vector3d::UnitY()));
    ref->push_back({0.1 * static_cast<double>(i), furrow::Pose(q, p)});
    furrow::Vector6d xi;
    for (int k = 0; k < 6; ++k)
      xi[k] = noise(rng);
    est->push_back({ref->back().t_s, ref->back().pose * furrow::Pose::Exp(xi)});
  }
}

}  // namespace

int main() {
  furrow::Trajectory ref, est;
  const bool real = std::ifstream(kGt).good() && std::ifstream(kOrb).good();
  if (real) {
    ref = furrow::datasets::ReadTrajectory(kGt, furrow::datasets::TrajectoryFormat::kKitti);
    est = furrow::datasets::ReadTrajectory(kOrb, furrow::datasets::TrajectoryFormat::kKitti);
    std::printf("data: KITTI 00, ORB-SLAM vs ground truth (%zu poses)\n", ref.size());
  } else {
    Synthetic(&ref, &est);
    std::printf("data: %s is absent; synthetic trajectory of %zu poses\n", kGt, ref.size());
  }
  furrow::eval::EvalConfig config;
  config.association = furrow::eval::AssociationMode::kIndex;
  std::vector<double> ms;
  furrow::eval::EvalResult result;
  for (int run = 0; run < kRuns; ++run) {
    const furrow::Stopwatch watch;
    result = furrow::eval::Evaluate(ref, est, config);
    ms.push_back(watch.ElapsedMs());
  }
  std::printf("ATE rmse %.5f m, KITTI t_err %.4f %%, r_err %.4f deg/100m, %zu segments\n",
              result.ate.rmse, result.kitti ? result.kitti->t_err_pct : 0.0,
              result.kitti ? result.kitti->r_err_deg_per_100m : 0.0,
              result.kitti ? result.kitti->segments : 0);
  std::printf(
      "furrow eval (associate, align se3, ATE, RPE, KITTI drift): median %.2f ms, best %.2f "
      "ms over %d runs\n",
      furrow::Percentile(ms, 50.0), *std::min_element(ms.begin(), ms.end()), kRuns);
  return result.valid ? 0 : 1;
}

// furrow_odometry_run: runs frontend::Odometry over a dataset (furrow log, KITTI or EuRoC
// folder) or over frames rendered in memory by the simulator, writes the tracked frames' T_w_c
// as a TUM trajectory, and prints per-stage timing (median, p95), tracking counts and, when the
// input has ground truth for every frame and tracking never failed, the KITTI drift. The stage
// times are wall times; "total per frame (cpu)" is the process CPU time of Track (all threads),
// which holds on a machine shared with other work.
//   furrow_odometry_run LOG OUT.txt [--frames N]
//   furrow_odometry_run sim:SCENARIO[:SCALE[:SECONDS]] OUT.txt [--frames N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "furrow/core/errors.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "furrow/eval/kitti_drift.hpp"
#include "furrow/frontend/odometry.hpp"
#include "furrow/sim/simulator.hpp"

namespace {

using furrow::StereoFrame;

/// Frames from either a dataset folder or the simulator.
class Source {
 public:
  explicit Source(const std::string& spec) {
    if (spec.rfind("sim:", 0) == 0) {
      furrow::sim::SimConfig config;
      std::string rest = spec.substr(4);
      const auto next = [&rest]() {
        const std::size_t colon = rest.find(':');
        std::string head = rest.substr(0, colon);
        rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
        return head;
      };
      const std::string name = next();
      const auto scenario = furrow::EnumFromName(furrow::sim::kScenarioNames, name);
      if (!scenario) throw furrow::InputError(spec, "", "unknown scenario '" + name + "'");
      config.scenario = *scenario;
      if (!rest.empty()) config.scale = std::stod(next());
      if (!rest.empty()) config.duration_s = std::stod(next());
      sim_ = std::make_unique<furrow::sim::Simulator>(config);
    } else {
      dataset_ = furrow::datasets::OpenDataset(spec);
    }
  }
  std::size_t Size() const { return sim_ ? sim_->size() : dataset_->Size(); }
  StereoFrame Frame(std::size_t i) const {
    return sim_ ? sim_->Render(i).stereo : dataset_->Frame(i);
  }
  const furrow::StereoCamera& Camera() const { return sim_ ? sim_->Camera() : dataset_->Camera(); }
  std::optional<furrow::Trajectory> GroundTruth() const {
    if (sim_) return sim_->GroundTruth();
    return dataset_->GroundTruth();
  }

 private:
  std::unique_ptr<furrow::sim::Simulator> sim_;
  std::unique_ptr<furrow::datasets::Dataset> dataset_;
};

struct Tally {
  std::size_t frames = 0, lost = 0, keyframes = 0, inliers = 0, features = 0, stereo = 0;
  int segments = 0;
};

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void AddTimes(const furrow::frontend::TrackResult& r, furrow::StageTimer* timer) {
  timer->Add("extraction (left)", r.times.extract_left);
  timer->Add("extraction (right)", r.times.extract_right);
  timer->Add("stereo matching", r.times.stereo);
  timer->Add("tracking", r.times.tracking);
  timer->Add("total per frame", r.times.total);
}

void PrintDrift(const furrow::Trajectory& gt, const furrow::Trajectory& est) {
  const furrow::eval::KittiDrift drift = furrow::eval::ComputeKittiDrift(gt, est);
  if (drift.segments == 0) {
    std::printf("KITTI drift: trajectory shorter than 100 m\n");
    return;
  }
  std::printf("KITTI drift: t_err %.3f %%, r_err %.4f deg/100 m (%zu segments)\n", drift.t_err_pct,
              drift.r_err_deg_per_100m, drift.segments);
}

int Run(const std::string& spec, const std::string& out, std::size_t max_frames) {
  const Source source(spec);
  furrow::frontend::Odometry odometry(source.Camera());
  furrow::StageTimer timer;
  furrow::Trajectory estimate;
  Tally tally;
  const std::size_t n = std::min(source.Size(), max_frames);
  for (std::size_t i = 0; i < n; ++i) {
    const StereoFrame frame = source.Frame(i);
    const double cpu0 = ProcessCpuMs();
    const furrow::frontend::TrackResult r = odometry.Track(frame);
    const double cpu_ms = ProcessCpuMs() - cpu0;
    AddTimes(r, &timer);
    timer.Add("total per frame (cpu)", cpu_ms);
    ++tally.frames;
    tally.features += static_cast<std::size_t>(r.counts.features_left);
    tally.stereo += static_cast<std::size_t>(r.counts.stereo_matches);
    tally.inliers += static_cast<std::size_t>(r.counts.inliers);
    tally.segments = r.segment + 1 > tally.segments ? r.segment + 1 : tally.segments;
    if (r.keyframe) ++tally.keyframes;
    if (!r.T_w_c) {
      ++tally.lost;
      std::printf("frame %zu: %s\n", i, r.reason.c_str());
      continue;
    }
    estimate.push_back({frame.t_s, *r.T_w_c});
  }
  furrow::datasets::WriteTrajectory(out, estimate, furrow::datasets::TrajectoryFormat::kTum);
  const double f = tally.frames > 0 ? static_cast<double>(tally.frames) : 1.0;
  std::printf("%zu frames (%dx%d), %zu lost, %zu keyframes, %d segments\n", tally.frames,
              source.Camera().width, source.Camera().height, tally.lost, tally.keyframes,
              tally.segments);
  std::printf("mean per frame: %.0f features (left), %.0f stereo matches, %.0f inliers\n",
              static_cast<double>(tally.features) / f, static_cast<double>(tally.stereo) / f,
              static_cast<double>(tally.inliers) / f);
  std::printf("%s", timer.Table().c_str());
  const std::optional<furrow::Trajectory> gt = source.GroundTruth();
  if (gt && tally.lost == 0 && gt->size() >= n) {
    PrintDrift(furrow::Trajectory(gt->begin(), gt->begin() + static_cast<std::ptrdiff_t>(n)),
               estimate);
  }
  std::printf("trajectory written to %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--frames")) {
    std::fprintf(stderr,
                 "usage: furrow_odometry_run LOG|sim:SCENARIO[:SCALE[:SECONDS]] OUT.txt "
                 "[--frames N]\n");
    return 2;
  }
  try {
    const std::size_t frames = argc == 5 ? std::stoul(argv[4]) : static_cast<std::size_t>(-1);
    return Run(argv[1], argv[2], frames);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow_odometry_run: %s\n", e.what());
    return 2;
  }
}

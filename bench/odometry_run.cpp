// furrow_odometry_run: runs frontend::Odometry over a dataset (furrow log, KITTI or EuRoC
// folder) or over frames rendered in memory by the simulator, writes the tracked frames' T_w_c
// as a TUM trajectory, and prints per-stage timing (median, p95), tracking counts and, when the
// input has ground truth for every frame and tracking never failed, the KITTI drift. The stage
// times are wall times; "total per frame (cpu)" is the process CPU time of Track (all threads),
// which holds on a machine shared with other work.
// The last line is the calibration health (frontend/rectification.hpp): the right image's
// rectification residual as the frontend estimated it.
//   furrow_odometry_run LOG OUT.txt [--frames N] [OPTIONS]
//   furrow_odometry_run sim:SCENARIO[:SCALE[:SECONDS]] OUT.txt [--frames N] [OPTIONS]
// OPTIONS: --seed N (simulator seed); --camera realistic|ideal (the simulator's camera preset,
// realistic by default); --sensor KEY=VALUE (a simulator camera key, as furrow
// simulate --sensor; realistic camera by default); --residual DY,ROLL_DEG,SCALE (resample every
// right image with that rectification residual first: a miscalibrated rig); --no-correct (measure
// the residual but do not correct it); --correct-columns (frontend.rectification.correct_columns);
// --reference-m M (frontend.keyframe.reference_max_translation_m).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
  Source(const std::string& spec, std::uint64_t seed, furrow::sim::SensorPreset camera,
         const std::vector<std::pair<std::string, double>>& sensor) {
    if (spec.rfind("sim:", 0) == 0) {
      furrow::sim::SimConfig config;
      config.seed = seed;
      config.sensor = furrow::sim::PresetModel(camera);
      for (const auto& [key, value] : sensor) {
        bool known = false;
        for (const auto& f : furrow::sim::SensorModelFields()) {
          if (f.spec.key != key) continue;
          f.set(config.sensor, value);
          known = true;
        }
        if (!known) throw furrow::InputError("--sensor", key, "unknown key");
      }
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

struct Options {
  std::size_t frames = static_cast<std::size_t>(-1);
  std::uint64_t seed = 1;
  std::optional<furrow::frontend::RectificationResidual> residual;
  bool correct = true;
  bool correct_columns = false;
  double reference_m = furrow::frontend::KeyframeConfig{}.reference_max_translation_m;
  furrow::sim::SensorPreset camera = furrow::sim::SensorPreset::kRealistic;
  std::vector<std::pair<std::string, double>> sensor;  ///< simulator camera keys overridden
};

/// The right image a rig with rectification residual `r` would have taken, its focal mismatch
/// `r.scale` on both axes, as a lens's is (the monitor measures its vertical part).
cv::Mat Miscalibrate(const cv::Mat& right, const furrow::StereoCamera& camera,
                     furrow::frontend::RectificationResidual r) {
  r.scale_columns = r.scale;
  const cv::Point2d o = r.Apply(camera, {0, 0}), ex = r.Apply(camera, {1, 0}) - o,
                    ey = r.Apply(camera, {0, 1}) - o;
  const cv::Matx23d forward(ex.x, ey.x, o.x, ex.y, ey.y, o.y);
  cv::Mat out;
  cv::warpAffine(right, out, forward, right.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

int Run(const std::string& spec, const std::string& out, const Options& options) {
  const Source source(spec, options.seed, options.camera, options.sensor);
  furrow::frontend::FrontendConfig config;
  config.rectification.correct = options.correct;
  config.rectification.correct_columns = options.correct_columns;
  config.keyframe.reference_max_translation_m = options.reference_m;
  furrow::frontend::Odometry odometry(source.Camera(), config);
  furrow::StageTimer timer;
  furrow::Trajectory estimate;
  Tally tally;
  const std::size_t n = std::min(source.Size(), options.frames);
  for (std::size_t i = 0; i < n; ++i) {
    StereoFrame frame = source.Frame(i);
    if (options.residual)
      frame.right = Miscalibrate(frame.right, source.Camera(), *options.residual);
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
  std::printf("rectification: %s\n", odometry.rectification().Describe().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "usage: furrow_odometry_run LOG|sim:SCENARIO[:SCALE[:SECONDS]] OUT.txt [--frames N] "
      "[--seed N] [--camera realistic|ideal] [--sensor KEY=VALUE]... [--residual "
      "DY,ROLL_DEG,SCALE] [--no-correct] [--correct-columns] [--reference-m M]\n";
  if (argc < 3) {
    std::fprintf(stderr, "%s", usage);
    return 2;
  }
  try {
    Options options;
    for (int i = 3; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--frames" && has_value) {
        options.frames = std::stoul(argv[++i]);
      } else if (arg == "--seed" && has_value) {
        options.seed = std::stoull(argv[++i]);
      } else if (arg == "--residual" && has_value) {
        furrow::frontend::RectificationResidual r;
        double roll_deg = 0.0;
        if (std::sscanf(argv[++i], "%lf,%lf,%lf", &r.dy_px, &roll_deg, &r.scale) != 3) {
          throw furrow::InputError("--residual", "", "expected DY,ROLL_DEG,SCALE");
        }
        r.roll_rad = roll_deg * M_PI / 180.0;
        options.residual = r;
      } else if (arg == "--camera" && has_value) {
        const auto preset = furrow::EnumFromName(furrow::sim::kSensorPresetNames, argv[++i]);
        if (!preset) throw furrow::InputError("--camera", "", "expected realistic or ideal");
        options.camera = *preset;
      } else if (arg == "--sensor" && has_value) {
        const std::string kv = argv[++i];
        const std::size_t eq = kv.find('=');
        if (eq == std::string::npos) throw furrow::InputError("--sensor", "", "expected KEY=VALUE");
        options.sensor.emplace_back(kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
      } else if (arg == "--no-correct") {
        options.correct = false;
      } else if (arg == "--correct-columns") {
        options.correct_columns = true;
      } else if (arg == "--reference-m" && has_value) {
        options.reference_m = std::stod(argv[++i]);
      } else {
        std::fprintf(stderr, "%s", usage);
        return 2;
      }
    }
    return Run(argv[1], argv[2], options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow_odometry_run: %s\n", e.what());
    return 2;
  }
}

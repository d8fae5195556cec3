// furrow_calibration_bench: what a real rig's camera does to the whole system. One simulated
// field (seed, scale, duration as options) rendered three ways, each run through slam::Pipeline
// with loops, ground truth from the simulator:
//   ideal          exact images (SensorPreset::kIdeal)
//   realistic      the realistic camera (noise, exposure, vignetting, blur, its small residual)
//   miscalibrated  the realistic camera with a rectification residual of --residual DY,ROLL_DEG
//                  (right camera, pixels at scale 1, camera roll in degrees; default 0.6, 0.05)
// and, for the miscalibrated log, once more with the frontend's online correction off. Per run:
// odometry KITTI drift, ATE odometry -> with loops, loops accepted, the residual estimated.
//   furrow_calibration_bench [--seed N] [--scale S] [--duration-s T] [--residual DY,ROLL]
//                            [--vocab FILE]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "furrow/core/angles.hpp"
#include "furrow/eval/eval.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow {
namespace {

struct Case {
  const char* name;
  sim::SensorModel sensor;
  bool correct = true;
};

void RunCase(const Case& c, sim::SimConfig config, const vocab::Vocabulary& vocabulary) {
  config.sensor = c.sensor;
  const sim::Simulator simulator(config);
  slam::PipelineSettings settings;
  settings.frontend.rectification.correct = c.correct;
  slam::Pipeline pipeline(simulator.Camera(), &vocabulary, settings);
  for (std::size_t i = 0; i < simulator.size(); ++i)
    pipeline.Feed(simulator.Render(i).stereo);
  pipeline.Finish();
  const Trajectory& truth = simulator.GroundTruth();
  const eval::EvalResult odo = eval::Evaluate(truth, pipeline.OdometryTrajectory());
  const eval::EvalResult loops = eval::Evaluate(truth, pipeline.Trajectory());
  int accepted = 0;
  for (const slam::LoopCandidate& l : pipeline.loops())
    accepted += l.decision == slam::LoopDecision::kAccepted;
  const frontend::RectificationHealth& h = pipeline.rectification();
  std::printf(
      "%-28s t_err %6.3f %%  r_err %6.3f deg/100 m  ATE %.3f -> %.3f m  loops %4d of %4zu"
      "  residual dy %+.3f px roll %+.4f deg scale %+.1e%s\n",
      c.name, odo.kitti ? odo.kitti->t_err_pct : -1.0,
      odo.kitti ? odo.kitti->r_err_deg_per_100m : -1.0, odo.ate.rmse, loops.ate.rmse, accepted,
      pipeline.loops().size(), h.estimate.dy_px, h.estimate.roll_rad * kRadToDeg, h.estimate.scale,
      h.correcting ? " (corrected)" : "");
}

}  // namespace
}  // namespace furrow

int main(int argc, char** argv) {
  furrow::sim::SimConfig config;
  config.seed = 4;
  config.scale = 0.5;
  config.duration_s = 60.0;
  double dy = 0.6, roll = 0.05;
  const char* src = std::getenv("FURROW_SOURCE_DIR");
  std::string vocab_path =
      std::string(src != nullptr ? src : FURROW_SOURCE_TREE) + "/vocab/furrow_default.fvoc";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i], value = argv[i + 1];
    if (arg == "--seed") {
      config.seed = std::strtoull(value.c_str(), nullptr, 10);
    } else if (arg == "--scale") {
      config.scale = std::strtod(value.c_str(), nullptr);
    } else if (arg == "--duration-s") {
      config.duration_s = std::strtod(value.c_str(), nullptr);
    } else if (arg == "--residual") {
      if (std::sscanf(value.c_str(), "%lf,%lf", &dy, &roll) != 2) {
        std::fprintf(stderr, "furrow_calibration_bench: --residual expects DY,ROLL_DEG\n");
        return 2;
      }
    } else if (arg == "--vocab") {
      vocab_path = value;
    } else {
      std::fprintf(stderr,
                   "usage: furrow_calibration_bench [--seed N] [--scale S] [--duration-s T] "
                   "[--residual DY,ROLL_DEG] [--vocab FILE]\n");
      return 2;
    }
  }
  try {
    const furrow::vocab::Vocabulary vocabulary = furrow::vocab::ReadVocabulary(vocab_path);
    std::printf(
        "field, seed %llu, scale %g, %g s; miscalibrated: right camera %g px (at scale 1) lower, "
        "rolled %g deg\n",
        static_cast<unsigned long long>(config.seed), config.scale, config.duration_s, dy, roll);
    const furrow::sim::SensorModel ideal =
        furrow::sim::PresetModel(furrow::sim::SensorPreset::kIdeal);
    const furrow::sim::SensorModel realistic =
        furrow::sim::PresetModel(furrow::sim::SensorPreset::kRealistic);
    furrow::sim::SensorModel off = realistic;
    off.right_dy_px = dy;
    off.right_roll_deg = roll;
    furrow::RunCase({"ideal", ideal, true}, config, vocabulary);
    furrow::RunCase({"realistic", realistic, true}, config, vocabulary);
    furrow::RunCase({"miscalibrated", off, true}, config, vocabulary);
    furrow::RunCase({"miscalibrated, uncorrected", off, false}, config, vocabulary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "furrow_calibration_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}

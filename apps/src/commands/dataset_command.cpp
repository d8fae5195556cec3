// `furrow dataset info PATH`: opens a dataset the way `furrow run` will, and prints what it
// found (kind, frames, duration, rectified camera, ground truth, warnings). With --check it
// also loads every frame, so a corrupt image is found before a long run.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands/commands.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/dataset.hpp"

namespace furrow::apps::cli {
namespace {

struct DatasetArgs {
  std::string path;
  std::string ground_truth;
  std::string ground_truth_frame =
      NameOf(datasets::kGroundTruthFrameNames, datasets::DatasetOptions{}.ground_truth_frame);
  std::string calibration;
  datasets::BagTopics bag;
  bool check = false;
};

void PrintSummary(const datasets::Dataset& ds) {
  const StereoCamera& cam = ds.Camera();
  const std::size_t n = ds.Size();
  const double duration = n > 1 ? ds.Stamp(n - 1) - ds.Stamp(0) : 0.0;
  std::printf("dataset      %s (%s)\n", ds.Path().c_str(), ds.Kind().c_str());
  std::printf("frames       %zu stereo pairs, %.3f s", n, duration);
  if (n > 1) std::printf(" (%.2f Hz)", static_cast<double>(n - 1) / duration);
  std::printf("\ncamera       %dx%d  fx %.4f  fy %.4f  cx %.4f  cy %.4f  baseline %.6f m\n",
              cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy, cam.baseline_m);
  if (ds.GroundTruth()) {
    std::printf("ground truth %zu poses at frame stamps%s\n", ds.GroundTruth()->size(),
                ds.GroundTruthPositionsOnly() ? " (positions only)" : "");
  } else {
    std::printf("ground truth none\n");
  }
  for (const auto& w : ds.Warnings())
    std::printf("warning      %s\n", w.c_str());
}

int RunInfo(const DatasetArgs& args) {
  datasets::DatasetOptions options;
  options.ground_truth = args.ground_truth;
  options.calibration = args.calibration;
  options.ground_truth_frame = ParseName("--gt-frame", "ground-truth frame",
                                         datasets::kGroundTruthFrameNames, args.ground_truth_frame);
  options.bag = args.bag;
  RequireBagForTopics(args.path, args.bag);
  if (!args.bag.ground_truth.empty() && !args.ground_truth.empty()) {
    throw InputError("--gt-topic", "", "give either --gt FILE or --gt-topic TOPIC, not both");
  }
  const std::unique_ptr<datasets::Dataset> ds = datasets::OpenDataset(args.path, options);
  PrintSummary(*ds);
  if (args.check) {
    for (std::size_t i = 0; i < ds->Size(); ++i)
      ds->Frame(i);  // throws on the first bad image
    std::printf("check        all %zu frames load\n", ds->Size());
  }
  return 0;
}

}  // namespace

Runner AddDatasetCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "dataset", "Inspect a stereo dataset (furrow log, KITTI, EuRoC, ROS1 bag)");
  sub->require_subcommand(1);
  CLI::App* info = sub->add_subcommand("info", "Open a dataset and print what was found");
  auto args = std::make_shared<DatasetArgs>();
  info->add_option("PATH", args->path, "datasets::Dataset folder or ROS1 bag")->required();
  info->add_option("--gt", args->ground_truth, "Ground-truth file (KITTI poses/NN.txt, EuRoC csv)");
  info->add_option("--gt-frame", args->ground_truth_frame,
                   "Frame of a EuRoC ground-truth csv given with --gt: body (as EuRoC's own "
                   "state_groundtruth_estimate0) or cam0 (already the left camera)")
      ->capture_default_str();
  info->add_option("--calib", args->calibration, "Camera file overriding the dataset's own");
  AddBagTopicOptions(info, &args->bag);
  info->add_flag("--check", args->check, "Also load every frame");
  return [args]() { return RunInfo(*args); };
}

}  // namespace furrow::apps::cli

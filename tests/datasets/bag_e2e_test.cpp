// The whole pipeline on a ROS1 bag: the simulated field written once as a bag (lz4,
// mono8 stereo, CameraInfo, PoseStamped ground truth, one right image without a partner) and
// once as a furrow log; `furrow run`'s pipeline over both must give identical trajectories.
#include <gtest/gtest.h>

#include <cstdio>

#include "dataset_fixtures.hpp"
#include "furrow/config/camera_files.hpp"
#include "furrow/datasets/dataset.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"
#include "support/bag_writer.hpp"
#include "support/trajectories.hpp"

namespace furrow::datasets::testing {
namespace {

constexpr double kT0 = 1000.0;  // bag stamps must be after 0

struct Result {
  Trajectory loops, odometry, ground_truth;
  std::size_t frames = 0, keyframes = 0, accepted = 0;
};

Result RunPipeline(const Dataset& dataset, const vocab::Vocabulary& vocabulary) {
  slam::Pipeline pipeline(dataset.Camera(), &vocabulary, slam::PipelineSettings{});
  for (std::size_t i = 0; i < dataset.Size(); ++i)
    pipeline.Feed(dataset.Frame(i));
  pipeline.Finish();
  Result r;
  r.loops = pipeline.Trajectory();
  r.odometry = pipeline.OdometryTrajectory();
  r.ground_truth = dataset.GroundTruth() ? *dataset.GroundTruth() : Trajectory{};
  r.frames = dataset.Size();
  r.keyframes = pipeline.keyframes().size();
  for (const slam::LoopCandidate& c : pipeline.loops())
    r.accepted += c.decision == slam::LoopDecision::kAccepted;
  return r;
}

TEST(BagPipeline, ABagAndTheSameFramesAsAFurrowLogGiveIdenticalTrajectories) {
  sim::SimConfig config;
  config.scale = 0.5;
  config.duration_s = 45.0;
  config.threads = 1;  // one core per test: ctest -j runs the tests side by side
  const sim::Simulator simulator(config);
  TempDir dir;
  const fs::path log = dir.path() / "log";
  TestBag bag;
  bag.camera = simulator.Camera();
  std::vector<double> times;
  for (std::size_t i = 0; i < simulator.size(); ++i) {
    const sim::SimFrame f = simulator.Render(i);
    const double t = kT0 + f.stereo.t_s;
    times.push_back(t);
    WriteImage(log / "left" / (IndexName(static_cast<int>(i))), f.stereo.left);
    WriteImage(log / "right" / (IndexName(static_cast<int>(i))), f.stereo.right);
    bag.left.push_back({Ns(t), f.stereo.left});
    bag.right.push_back({Ns(t), f.stereo.right});
    if (i == 100) bag.right.push_back({Ns(t + 0.05), f.stereo.left});  // no left partner
  }
  WriteTimes(log / "times.txt", times);
  config::WriteRectifiedCamera(log / "calib.yaml", simulator.Camera());
  Trajectory gt = simulator.GroundTruth();
  for (StampedPose& p : gt)
    p.t_s += kT0;
  WriteTrajectory(log / "groundtruth.txt", gt, TrajectoryFormat::kTum);
  bag.ground_truth = gt;
  WriteTestBag(dir / "field.bag", bag);
  bag = TestBag{};  // the images are on disk now

  DatasetOptions options;
  options.bag.left = "/cam0/image_raw";
  options.bag.right = "/cam1/image_raw";
  options.bag.ground_truth = "/ground_truth/pose";
  const auto from_bag = OpenDataset(dir / "field.bag", options);
  const auto from_log = OpenDataset(log);
  ASSERT_EQ(from_bag->Size(), from_log->Size());
  ASSERT_FALSE(from_bag->Warnings().empty());
  EXPECT_NE(from_bag->Warnings()[0].find("0 left and 1 right image(s) have no partner"),
            std::string::npos)
      << from_bag->Warnings()[0];
  const vocab::Vocabulary vocabulary = vocab::ReadVocabulary(FURROW_DEFAULT_VOCAB);
  const Result b = RunPipeline(*from_bag, vocabulary);
  const Result l = RunPipeline(*from_log, vocabulary);
  std::printf(
      "[ bag ] field %.0f s: %zu frames, %zu keyframes, %zu loops accepted (bag) / %zu (log)\n",
      config.duration_s, b.frames, b.keyframes, b.accepted, l.accepted);
  EXPECT_GT(b.accepted, 0u);  // the loops are part of what is compared
  EXPECT_EQ(b.accepted, l.accepted);
  EXPECT_EQ(b.keyframes, l.keyframes);
  furrow::testing::ExpectIdenticalTrajectories(b.odometry, l.odometry, "odometry");
  furrow::testing::ExpectIdenticalTrajectories(b.loops, l.loops, "with loops");
  // Ground truth: the same poses (the TUM text and the PoseStamped doubles may differ in the
  // last bit once the quaternions are normalised).
  ASSERT_EQ(b.ground_truth.size(), l.ground_truth.size());
  for (std::size_t i = 0; i < b.ground_truth.size(); ++i) {
    ASSERT_EQ(b.ground_truth[i].t_s, l.ground_truth[i].t_s);
    ASSERT_LT((b.ground_truth[i].pose.Inverse() * l.ground_truth[i].pose).Log().norm(), 1e-12);
  }
}

}  // namespace
}  // namespace furrow::datasets::testing

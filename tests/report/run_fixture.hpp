// The two short simulated runs the `furrow run` output tests share (3 s at scale 0.25, rendered
// once for the RunReport suite): loops off with one unreadable frame, and loops on with the
// shipped vocabulary and a loop detector relaxed so that the short straight log closes loops
// between nearby keyframes, half of its verified loops given an injected aliased twin. Both
// evaluated against the simulator's truth; the RunInfo carries user-controlled strings with every
// character HTML must escape.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "checks.hpp"
#include "furrow/report/run_report.hpp"
#include "furrow/sim/simulator.hpp"
#include "furrow/slam/ledger.hpp"
#include "furrow/slam/pipeline.hpp"
#include "furrow/vocab/io.hpp"

namespace furrow::report::testing {

inline constexpr std::size_t kGapFrame = 7;  // unreadable in the loops-off run

// Strings a user controls, with every character that needs escaping in HTML.
inline const std::string kInput = "fields/a<b>&\"c.flog";
inline const std::string kConfigYaml = "pipeline:\n  loops: true  # <not a tag> & \"quoted\"\n";

struct SimRun {
  std::unique_ptr<slam::Pipeline> pipeline;
  RunInfo info;  ///< with the evaluation
};

struct Shared {
  sim::Simulator simulator{[] {
    sim::SimConfig c;
    c.sensor = sim::PresetModel(sim::SensorPreset::kIdeal);
    c.scale = 0.25;
    c.duration_s = 3.0;
    c.threads = 1;
    return c;
  }()};
  vocab::Vocabulary vocabulary = vocab::ReadVocabulary(FURROW_DEFAULT_VOCAB);
  SimRun off, on;
};

inline RunInfo Info(const sim::Simulator& simulator, const std::string& vocabulary) {
  RunInfo info;
  info.input = kInput;
  info.kind = "furrow<log>";
  info.vocabulary = vocabulary;
  info.vocabulary_checksum = vocabulary.empty() ? "" : "0123456789abcdef";
  info.command_line = "furrow run '" + kInput + "' -o out";
  info.config_yaml = kConfigYaml;
  info.frames = simulator.size();
  info.wall_s = 1.5;
  info.data_s = 2.9;
  info.peak_memory_mb = 123.0;
  info.alignment = "se3";
  info.warnings = {"frame 7 <unreadable> & skipped"};
  info.ground_truth = simulator.GroundTruth();
  return info;
}

class RunReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new Shared;
    const sim::Simulator& simulator = shared_->simulator;
    slam::PipelineSettings off;
    off.pipeline.loops = false;
    slam::PipelineSettings on;
    // Close loops between keyframes a fraction of a second apart on the small images (the
    // defaults want 20 s, long chains and more matches).
    on.loop.retrieval.min_gap_s = 0.3;
    on.loop.retrieval.min_island_span_s = 0.0;
    on.loop.retrieval.k = 0;
    on.loop.geometry.ratio = 0.8;
    on.loop.geometry.min_matches = 8;
    on.loop.geometry.min_inliers = 8;
    on.pipeline.inject_false_loops = 0.5;  // the outputs mark injected loops
    shared_->off.pipeline = std::make_unique<slam::Pipeline>(simulator.Camera(), nullptr, off);
    shared_->on.pipeline =
        std::make_unique<slam::Pipeline>(simulator.Camera(), &shared_->vocabulary, on);
    std::vector<std::optional<Pose>> gt_frames;
    for (std::size_t i = 0; i < simulator.size(); ++i) {
      const sim::SimFrame frame = simulator.Render(i);
      if (i == kGapFrame) {
        shared_->off.pipeline->FeedGap(i, frame.stereo.t_s);
      } else {
        shared_->off.pipeline->Feed(frame.stereo);
      }
      shared_->on.pipeline->Feed(frame.stereo);
      gt_frames.push_back(frame.T_w_c);
    }
    for (SimRun* run : {&shared_->off, &shared_->on}) {
      run->pipeline->Finish();
      const bool loops = run->pipeline->settings().pipeline.loops;
      run->info = Info(simulator, loops ? FURROW_DEFAULT_VOCAB : "");
      run->info.unreadable = loops ? 0 : 1;
      run->info.evaluation = slam::EvaluateRun(*run->pipeline, simulator.GroundTruth(), gt_frames,
                                               eval::EvalConfig{}, {}, 1);
    }
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  static const SimRun& Off() { return shared_->off; }
  static const SimRun& On() { return shared_->on; }
  /// `run`'s info without ground truth.
  static RunInfo WithoutTruth(const SimRun& run) {
    RunInfo info = run.info;
    info.evaluation.reset();
    info.ground_truth.clear();
    return info;
  }
  static std::optional<Json> ParseJson(const std::string& text) {
    JsonParser parser;
    std::optional<Json> json = parser.Parse(text);
    EXPECT_TRUE(json) << parser.error() << "\n" << text;
    return json;
  }

  inline static Shared* shared_ = nullptr;
};

}  // namespace furrow::report::testing

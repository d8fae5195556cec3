// What `furrow loops` writes: loops.csv (one row per keyframe: status, every stage's counts,
// scores, relative pose, error versus ground truth), the JSON summary (--json and loops.json),
// the text summary, and with ground truth the trajectory from above with the detections as
// crosses coloured by error (loops_map.svg) and box plots of the errors (loops_errors.svg).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/statistics.hpp"
#include "furrow/eval/loop_metrics.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/loop/result.hpp"
#include "furrow/slam/loop_keyframes.hpp"

namespace furrow::report {

/// Everything one run of `furrow loops` found, for the writers below.
struct LoopsRun {
  std::string log;
  std::string keyframe_source;  ///< "frontend" or "ground truth (0.5 m / 10 deg)"
  loop::Mode mode = loop::Mode::kImproved;
  std::size_t frames = 0;
  std::vector<slam::KeyframeRecord> keyframes;  ///< features may be cleared after detection
  std::vector<loop::LoopResult> results;        ///< one per keyframe
  /// Per keyframe, the ground-truth check of its best candidate (has_match, both with truth).
  std::vector<std::optional<eval::DetectionCheck>> checks;
  std::optional<eval::LoopMetrics> metrics;     ///< when the keyframes have ground truth
  std::vector<std::optional<Pose>> gt_frames;   ///< ground truth of every frame (for the map)
  double keyframes_s = 0.0, detection_s = 0.0;  ///< wall time of the two phases
};

/// Fills checks and metrics from keyframes and results (metrics only with ground truth).
void Evaluate(const eval::LoopMetricsConfig& config, LoopsRun* run);

/// Per-stage timing over the keyframes: bow, query, retrieval, retrieval_total (the three),
/// geometry (only where it ran). Name and stats.
std::vector<std::pair<std::string, SampleStats>> StageTimes(
    const std::vector<loop::LoopResult>& results);
/// (status name, count) in the enum's order, all eight.
std::vector<std::pair<std::string, int>> StatusCounts(const std::vector<loop::LoopResult>& results);

std::string LoopsCsv(const LoopsRun& run);
std::string LoopsJson(const LoopsRun& run);
std::string LoopsText(const LoopsRun& run);
/// Top-down map (world x, y) of the ground-truth path with the detections (needs metrics).
std::string LoopsMapSvg(const LoopsRun& run);
/// Box plots of the distance, translation and rotation errors and of the ground-truth distance.
std::string LoopsErrorsSvg(const LoopsRun& run);

}  // namespace furrow::report

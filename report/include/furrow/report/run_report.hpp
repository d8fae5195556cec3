// What `furrow run` writes into its output folder (ARCHITECTURE.md "Files"), as strings the
// command writes atomically: keyframes.csv, loops.csv, metrics.json, run.yaml, report.html, and
// the final pose graph. The ledger and metrics need ground truth; without it they say so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "furrow/core/pose_graph.hpp"
#include "furrow/slam/ledger.hpp"
#include "furrow/slam/pipeline.hpp"

namespace furrow::report {

/// Facts about one run that are not in the Pipeline.
struct RunInfo {
  std::string input;                ///< the log as given
  std::string kind;                 ///< dataset kind
  std::string vocabulary;           ///< path, empty with loops off
  std::string vocabulary_checksum;  ///< 16 hex digits, empty with loops off
  std::string command_line;
  std::string config_yaml;     ///< the effective config as YAML (config::ToYaml)
  std::size_t frames = 0;      ///< frames in the log
  std::size_t unreadable = 0;  ///< frames whose images could not be read (gaps)
  std::vector<std::string> warnings;
  double wall_s = 0.0;             ///< processing wall time (reading, pipeline, final solve)
  double data_s = 0.0;             ///< time the log spans, seconds
  double peak_memory_mb = 0.0;     ///< resident set size at its peak
  std::string alignment;           ///< eval alignment mode name
  bool gt_positions_only = false;  ///< ground truth without orientations (GNSS)
  std::optional<slam::RunEvaluation> evaluation;  ///< with ground truth
  Trajectory ground_truth;                        ///< when given (for the report)
};

int Segments(const slam::Pipeline& pipeline);
/// Frames with a pose / lost by the frontend.
std::size_t TrackedFrames(const slam::Pipeline& pipeline);
std::size_t LostFrames(const slam::Pipeline& pipeline);
int AcceptedLoops(const slam::Pipeline& pipeline);
/// Loops with a pose that were not accepted (consistency, odometry evidence or backend).
int RejectedLoops(const slam::Pipeline& pipeline);
/// Loops injected by inject_false_loops (only those accepted, with `accepted_only`).
int InjectedLoops(const slam::Pipeline& pipeline, bool accepted_only);
/// Ground-truth length when known, else the odometry's, metres.
double LengthM(const slam::Pipeline& pipeline, const RunInfo& info);
double RealtimeFactor(const RunInfo& info);

/// The graph of the final solution: keyframe nodes at their corrected poses, odometry edges and
/// the loop edges the solution kept.
PoseGraph FinalGraph(const slam::Pipeline& pipeline);

std::string KeyframesCsv(const slam::Pipeline& pipeline);
std::string LoopsCsv(const slam::Pipeline& pipeline, const RunInfo& info);
std::string MetricsJson(const slam::Pipeline& pipeline, const RunInfo& info);
/// The effective config as YAML (`furrow run --config run.yaml` reproduces the run), with the
/// input, version, vocabulary checksum and command line as comments.
std::string RunYaml(const RunInfo& info);
/// report.html: one self-contained page (inline SVG, inline script, no network).
std::string ReportHtml(const slam::Pipeline& pipeline, const RunInfo& info);
/// The timing table printed at the end (median, p95 per stage, real-time factor).
std::string TimingTable(const slam::Pipeline& pipeline, const RunInfo& info);

}  // namespace furrow::report

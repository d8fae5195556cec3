// furrow::slam::Pipeline: the whole system of ARCHITECTURE.md "Data flow", one frame at a time.
// Frontend odometry -> keyframes -> loop detector -> pose graph (backend). Every keyframe is a
// node, every odometry edge carries the frontend's information; the loops the detector verifies
// are kept when they belong to the largest mutually consistent set (loop_consistency.hpp: the
// decision rule, with the odometry as drift-adaptive evidence), and the kept ones are loop edges
// of the graph, re-optimised warm-started (the backend's GNC may still reject one). Loops move in
// and out of the kept set as evidence arrives; Finish() leaves the final decision. Rejected loops
// stay in loops() with their reason. PipelineConfig::inject_false_loops adds aliased twins of
// verified loops (marked `injected`), a robustness experiment. Segments after a tracking loss stay
// apart until a loop connects them. Streaming: Feed() each frame (FeedGap() for one that could not
// be read), read Trajectory() at any time; Finish() runs the final optimisation. Synchronous, no
// I/O, deterministic.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "furrow/backend/backend.hpp"
#include "furrow/core/frame.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/core/stopwatch.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/frontend/odometry.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/loop/result.hpp"
#include "furrow/slam/config.hpp"
#include "furrow/slam/loop_acceptance.hpp"
#include "furrow/slam/loop_check.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::loop {
class Detector;
}  // namespace furrow::loop

namespace furrow::slam {

struct PipelineSettings {
  frontend::FrontendConfig frontend;
  loop::LoopConfig loop;  ///< geometry.scale_factor is taken from frontend.orb.scale_factor
  backend::BackendConfig backend;
  PipelineConfig pipeline;
};

struct FrameRecord {
  std::size_t index = 0;
  double t_s = 0.0;
  bool gap = false;  ///< not given to the frontend (unreadable image); no pose
  frontend::TrackStatus status = frontend::TrackStatus::kLost;
  std::string reason;                  ///< the frontend's (why lost, which keyframe criterion)
  int segment = -1;                    ///< tracking segment, -1 without a pose
  std::int64_t keyframe_id = -1;       ///< reference keyframe (its own when it made one)
  Pose T_kf_c;                         ///< pose in the reference keyframe (odometry)
  std::optional<Pose> T_w_c_odometry;  ///< the frontend's pose; absent when lost
  int inliers = 0;
};

struct KeyframeNode {
  std::int64_t id = 0;
  std::size_t frame_index = 0;
  double t_s = 0.0;
  int segment = 0;
  Pose T_w_c_odometry;
  int stereo_points = 0;
};

enum class LoopDecision {
  kAccepted,             ///< an edge of the final solution
  kRejectedGeometry,     ///< the detector's geometric check failed (no pose)
  kRejectedConsistency,  ///< not in the largest mutually consistent set of loops
  kRejectedOdometry,     ///< kept, but far off the drift its consistent set shows (evidence)
  kRejectedBackend,      ///< in the graph, left out by the backend's outlier rejection
};
/// "accepted", "rejected_geometry", "rejected_consistency", "rejected_odometry",
/// "rejected_backend".
const char* ToString(LoopDecision decision);

/// A loop candidate that reached the geometric check (LOOP_DETECTED or
/// NO_GEOMETRICAL_CONSISTENCY), with what the pipeline decided.
struct LoopCandidate {
  loop::LoopResult result;  ///< the detector's output (features dropped)
  LoopDecision decision = LoopDecision::kRejectedGeometry;
  std::string reason;      ///< one line: why rejected, or how accepted
  bool injected = false;   ///< an aliased twin made by inject_false_loops, not the detector's
  int revisit_event = -1;  ///< verified loops of one revisit event share this (0, 1, ...)
  /// Odometry check: squared Mahalanobis distance of the correction with the drift allowance
  /// of the last decision; NaN when not checked (no pose, or the keyframes in two segments).
  double chi2 = std::numeric_limits<double>::quiet_NaN();
  /// The correction the loop implies: T_m_q measured vs composed from the odometry (same
  /// segment only), translation m and rotation deg; NaN when not defined.
  double correction_m = std::numeric_limits<double>::quiet_NaN();
  double correction_deg = std::numeric_limits<double>::quiet_NaN();
  std::int64_t edge_id = -1;  ///< pose-graph edge, -1 when never added
};

class Pipeline {
 public:
  /// `vocabulary` must outlive the pipeline; it may be null only with settings.pipeline.loops
  /// false. The camera must be valid.
  Pipeline(const StereoCamera& camera, const vocab::Vocabulary* vocabulary,
           const PipelineSettings& settings);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// Tracks the frame; a new keyframe goes through loop detection and into the graph. Stamps
  /// must increase from call to call.
  const FrameRecord& Feed(const StereoFrame& frame);
  /// A frame that could not be read: recorded without a pose, the frontend never sees it.
  const FrameRecord& FeedGap(std::size_t index, double t_s);
  /// The final optimisation (when the graph holds a loop). Feed after Finish is allowed.
  void Finish();

  /// Loop-corrected T_w_c of every frame with a pose so far (keyframes of the last solution,
  /// the others composed from their keyframe's odometry).
  furrow::Trajectory Trajectory() const;
  /// The frontend's own T_w_c of every frame with a pose.
  furrow::Trajectory OdometryTrajectory() const;
  /// The per-frame trajectory implied by keyframe poses `T_w_k` (e.g. a leave-one-out solution);
  /// keyframes missing from the map keep their composed estimate.
  furrow::Trajectory FrameTrajectory(const std::map<std::int64_t, Pose>& T_w_k) const;
  /// Loop-corrected keyframe poses by id (every keyframe).
  std::map<std::int64_t, Pose> KeyframePoses() const;

  const std::vector<FrameRecord>& frames() const { return frames_; }
  const std::vector<KeyframeNode>& keyframes() const { return keyframes_; }
  const std::vector<LoopCandidate>& loops() const { return loops_; }
  /// Every detector result, one per keyframe (features dropped), for loop precision/recall.
  const std::vector<loop::LoopResult>& detections() const { return detections_; }
  const backend::PoseGraphOptimizer& optimizer() const { return *optimizer_; }
  /// The stereo pair's calibration health as the frontend measures and corrects it.
  const frontend::RectificationHealth& rectification() const { return odometry_->rectification(); }
  /// The factor on the odometry edges' information in the graph (1 unless the kept loops show
  /// more drift than the configured minimum allowance; loop_consistency.hpp rule 5).
  double odometry_information_scale() const { return odometry_scale_; }
  /// The loop decision's state: per verified loop (in loops() order, rejected_geometry left out)
  /// and the drift the kept loops show.
  const LoopAcceptance& loop_acceptance() const { return acceptance_; }
  /// Summary of the last optimisation; nullopt when the graph was never optimised.
  const std::optional<backend::Summary>& last_summary() const { return last_summary_; }
  int optimisations() const { return optimisations_; }
  /// Wall times, ms: per frame "extract_left", "extract_right", "stereo", "tracking",
  /// "frontend", "frame"; per keyframe "loop_detection"; per solve "backend". Callers may add
  /// their own stages (e.g. image reading).
  StageTimer& timer() { return timer_; }
  const StageTimer& timer() const { return timer_; }
  const PipelineSettings& settings() const { return settings_; }

 private:
  void AddKeyframe(frontend::TrackResult& r, std::size_t frame_index);
  void HandleLoop(const loop::LoopResult& result);
  /// A verified loop with a pose: into loops() and the consistency graph.
  void AddVerified(LoopCandidate c);
  /// The kept set into the graph (edges added, removed), each loop's decision; optimises when
  /// the edges changed. Returns whether the graph changed (then Optimise()).
  bool ApplyDecisions();
  /// One loop's decision and reason from its state; returns whether it belongs in the graph.
  bool DecideLoop(const LoopAcceptance::LoopState& state, std::size_t index);
  /// Runs the optimiser warm-started, keeps its solution, updates the loops' decisions.
  void Optimise();
  void UpdateDecisions();

  StereoCamera camera_;
  PipelineSettings settings_;
  std::unique_ptr<frontend::Odometry> odometry_;
  std::unique_ptr<loop::Detector> detector_;
  std::unique_ptr<backend::PoseGraphOptimizer> optimizer_;
  std::vector<FrameRecord> frames_;
  std::vector<KeyframeNode> keyframes_;  ///< index = keyframe id
  std::vector<LoopCandidate> loops_;
  std::vector<loop::LoopResult> detections_;
  LoopAcceptance acceptance_;
  std::vector<std::size_t> node_loop_;    ///< acceptance_'s loop -> loops_ index
  std::vector<std::string> base_reason_;  ///< by loops_ index: the decision's reason
  double odometry_scale_ = 1.0;           ///< applied to the odometry edges' information (rule 5)
  int verified_ = 0;                      ///< the detector's verified loops so far
  int revisit_events_ = 0;
  double last_verified_t_s_ = -1e300;
  std::map<std::int64_t, Pose> solution_;  ///< keyframe poses of the last optimisation
  std::optional<backend::Summary> last_summary_;
  int optimisations_ = 0;
  std::int64_t current_keyframe_ = -1;
  StageTimer timer_;
};

}  // namespace furrow::slam

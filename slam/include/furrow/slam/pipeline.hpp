// furrow::slam::Pipeline: the whole system of ARCHITECTURE.md "Data flow", one frame at a time.
// Frontend odometry -> keyframes -> loop detector -> pose graph (backend). Every keyframe is a
// node, every odometry edge carries the frontend's information; a loop the detector verifies is
// checked against the odometry between its keyframes (loop_check.hpp: chi-square, loop_chi2)
// when both lie in one tracking segment, then added as a loop edge and the graph re-optimised
// warm-started (the backend may still reject it as an outlier). Rejected loops stay in loops()
// with their reason. Segments after a tracking loss stay apart until a loop connects them.
// Streaming: Feed() each frame (FeedGap() for one that could not be read), read Trajectory() at
// any time; Finish() runs the final optimisation. Synchronous, no I/O, deterministic.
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
  kAccepted,          ///< an edge of the final solution
  kRejectedGeometry,  ///< the detector's geometric check failed (no pose)
  kRejectedOdometry,  ///< chi-square test against the odometry failed; never in the graph
  kRejectedBackend,   ///< in the graph, left out by the backend's outlier rejection
};
/// "accepted", "rejected_geometry", "rejected_odometry", "rejected_backend".
const char* ToString(LoopDecision decision);

/// A loop candidate that reached the geometric check (LOOP_DETECTED or
/// NO_GEOMETRICAL_CONSISTENCY), with what the pipeline decided.
struct LoopCandidate {
  loop::LoopResult result;  ///< the detector's output (features dropped)
  LoopDecision decision = LoopDecision::kRejectedGeometry;
  std::string reason;  ///< one line: why rejected, or how accepted
  /// Odometry check: squared Mahalanobis distance of the correction; NaN when not checked
  /// (no pose, or the two keyframes in different segments).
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
  /// Runs the optimiser warm-started, keeps its solution, updates the loops' decisions.
  void Optimise();
  void UpdateDecisions();

  StereoCamera camera_;
  PipelineSettings settings_;
  std::unique_ptr<frontend::Odometry> odometry_;
  std::unique_ptr<loop::Detector> detector_;
  std::unique_ptr<backend::PoseGraphOptimizer> optimizer_;
  std::vector<FrameRecord> frames_;
  std::vector<KeyframeNode> keyframes_;                       ///< index = keyframe id
  std::vector<std::optional<frontend::OdometryEdge>> edges_;  ///< by cur_id
  std::vector<LoopCandidate> loops_;
  std::vector<loop::LoopResult> detections_;
  std::map<std::int64_t, Pose> solution_;  ///< keyframe poses of the last optimisation
  std::optional<backend::Summary> last_summary_;
  int optimisations_ = 0;
  std::int64_t current_keyframe_ = -1;
  StageTimer timer_;
};

}  // namespace furrow::slam

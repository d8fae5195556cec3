// The pipeline of `furrow run` (pipeline.hpp): frontend -> loop detector -> pose graph.
#include "furrow/slam/pipeline.hpp"

#include <cmath>

#include "furrow/core/errors.hpp"
#include "furrow/core/format.hpp"
#include "furrow/frontend/keyframe.hpp"
#include "furrow/loop/detector.hpp"

namespace furrow::slam {
namespace {

/// Bitwise equality: "not moved by the loops" keeps odometry poses exact.
bool SamePose(const Pose& a, const Pose& b) {
  return a.translation() == b.translation() && a.quaternion().coeffs() == b.quaternion().coeffs();
}

const char* FailedGeometryStage(const loop::GeometryDiagnostics& d) {
  if (d.matches_right < 0) return "left ratio matches";
  if (d.four_way < 0) return "right ratio matches";
  if (d.in_band < 0) return "4-way matches";
  if (d.ransac_inliers < 0) return "points in the depth band";
  return "PnP inliers";
}

/// The loop from the same query to the neighbouring crop row: T_m_q displaced offset_m along the
/// match camera's x axis, to the right in even revisit events and to the left in odd ones.
LoopCandidate AliasedTwin(const LoopCandidate& c, double offset_m) {
  LoopCandidate twin = c;
  const double side = c.revisit_event % 2 == 0 ? 1.0 : -1.0;
  twin.injected = true;
  twin.result.T_m_q =
      Pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(side * offset_m, 0, 0)) * c.result.T_m_q;
  return twin;
}

}  // namespace

const char* ToString(LoopDecision decision) {
  switch (decision) {
    case LoopDecision::kAccepted:
      return "accepted";
    case LoopDecision::kRejectedGeometry:
      return "rejected_geometry";
    case LoopDecision::kRejectedConsistency:
      return "rejected_consistency";
    case LoopDecision::kRejectedOdometry:
      return "rejected_odometry";
    case LoopDecision::kRejectedBackend:
      return "rejected_backend";
  }
  return "unknown";
}

Pipeline::Pipeline(const StereoCamera& camera, const vocab::Vocabulary* vocabulary,
                   const PipelineSettings& settings)
    : camera_(camera), settings_(settings), acceptance_(settings.pipeline) {
  settings_.loop.geometry.scale_factor = settings_.frontend.orb.scale_factor;
  odometry_ = std::make_unique<frontend::Odometry>(camera_, settings_.frontend);
  if (settings_.pipeline.loops) {
    FURROW_CHECK(vocabulary != nullptr, "the pipeline needs a vocabulary to close loops");
    detector_ = std::make_unique<loop::Detector>(*vocabulary, camera_, settings_.loop);
  }
  optimizer_ = std::make_unique<backend::PoseGraphOptimizer>(settings_.backend);
}

Pipeline::~Pipeline() = default;

const FrameRecord& Pipeline::Feed(const StereoFrame& frame) {
  const Stopwatch watch;
  frontend::TrackResult r = odometry_->Track(frame);
  timer_.Add("extract_left", r.times.extract_left);
  timer_.Add("extract_right", r.times.extract_right);
  timer_.Add("stereo", r.times.stereo);
  timer_.Add("tracking", r.times.tracking);
  timer_.Add("frontend", r.times.total);
  FrameRecord rec;
  rec.index = frame.index;
  rec.t_s = frame.t_s;
  rec.status = r.status;
  rec.reason = r.reason;
  rec.inliers = r.counts.inliers;
  if (r.keyframe) AddKeyframe(r, frame.index);
  if (r.T_w_c) {
    rec.segment = r.segment;
    rec.T_w_c_odometry = *r.T_w_c;
    FURROW_CHECK(current_keyframe_ >= 0 &&
                     keyframes_[static_cast<std::size_t>(current_keyframe_)].segment == r.segment,
                 "a tracked frame without a keyframe in its segment");
    rec.keyframe_id = current_keyframe_;
    rec.T_kf_c =
        keyframes_[static_cast<std::size_t>(current_keyframe_)].T_w_c_odometry.Inverse() * *r.T_w_c;
  }
  frames_.push_back(std::move(rec));
  timer_.Add("frame", watch.ElapsedMs());
  return frames_.back();
}

const FrameRecord& Pipeline::FeedGap(std::size_t index, double t_s) {
  FrameRecord rec;
  rec.index = index;
  rec.t_s = t_s;
  rec.gap = true;
  rec.reason = "image unreadable";
  frames_.push_back(std::move(rec));
  return frames_.back();
}

void Pipeline::AddKeyframe(frontend::TrackResult& r, std::size_t frame_index) {
  frontend::Keyframe& kf = *r.keyframe;
  FURROW_CHECK(kf.id == static_cast<std::int64_t>(keyframes_.size()),
               "keyframe ids must count up from 0");
  KeyframeNode node;
  node.id = kf.id;
  node.frame_index = frame_index;
  node.t_s = kf.t_s;
  node.segment = kf.segment;
  node.T_w_c_odometry = kf.T_w_c;
  node.stereo_points = static_cast<int>(kf.features.points_c.size());
  keyframes_.push_back(node);
  acceptance_.AddKeyframe(kf.id, kf.segment, kf.T_w_c, r.edge);
  current_keyframe_ = kf.id;
  optimizer_->AddNode(kf.id, kf.T_w_c);
  if (r.measured) {
    optimizer_->AddEdge(r.measured->prev_id, r.measured->cur_id, r.measured->T_prev_cur,
                        odometry_scale_ * r.measured->information, EdgeKind::kOdometry);
  }
  if (!detector_) return;
  const Stopwatch watch;
  loop::LoopResult result = detector_->Process(kf);
  timer_.Add("loop_detection", watch.ElapsedMs());
  detections_.push_back(result);
  if (result.status == loop::LoopStatus::kLoopDetected ||
      result.status == loop::LoopStatus::kNoGeometricalConsistency) {
    HandleLoop(result);
  }
}

void Pipeline::HandleLoop(const loop::LoopResult& result) {
  LoopCandidate c;
  c.result = result;
  const loop::GeometryDiagnostics& d = result.geometry;
  if (result.status != loop::LoopStatus::kLoopDetected) {
    c.decision = LoopDecision::kRejectedGeometry;
    c.reason = std::string("geometric check failed at ") + FailedGeometryStage(d) + " (" +
               std::to_string(result.entries_tried) + " entries tried)";
    loops_.push_back(std::move(c));
    return;
  }
  if (!result.has_pose || result.information.isZero(0.0)) {
    c.decision = LoopDecision::kRejectedGeometry;
    c.reason = std::string("mode ") + loop::ToString(settings_.loop.mode) +
               " gives no relative pose with information for the graph";
    loops_.push_back(std::move(c));
    return;
  }
  c.decision = LoopDecision::kRejectedConsistency;
  if (result.query_t_s - last_verified_t_s_ > settings_.pipeline.revisit_gap_s) ++revisit_events_;
  last_verified_t_s_ = result.query_t_s;
  c.revisit_event = revisit_events_ - 1;
  const Stopwatch watch;
  // Injection: the k-th verified loop gets a twin when floor((k + 1) f) > floor(k f), so that
  // exactly the fraction f of them has one; the side alternates from one event to the next.
  const double f = settings_.pipeline.inject_false_loops;
  const bool inject = std::floor((verified_ + 1) * f) > std::floor(verified_ * f);
  ++verified_;
  LoopCandidate twin = inject ? AliasedTwin(c, settings_.pipeline.false_loop_offset_m) : c;
  AddVerified(std::move(c));
  if (inject) AddVerified(std::move(twin));
  const bool changed = ApplyDecisions();
  timer_.Add("loop_decision", watch.ElapsedMs());
  if (changed) Optimise();
}

void Pipeline::AddVerified(LoopCandidate c) {
  const loop::LoopResult& r = c.result;
  const std::size_t node = acceptance_.AddLoop({r.match_id, r.query_id, r.T_m_q, r.information});
  const std::optional<LoopCheck>& check = acceptance_.loops()[node].check;
  if (check) {
    c.correction_m = check->correction_m;
    c.correction_deg = check->correction_deg;
  }
  node_loop_.push_back(loops_.size());
  loops_.push_back(std::move(c));
  base_reason_.resize(loops_.size());
}

bool Pipeline::ApplyDecisions() {
  acceptance_.Decide();
  bool changed = false;
  for (std::size_t i = 0; i < node_loop_.size(); ++i) {
    const bool edge = DecideLoop(acceptance_.loops()[i], node_loop_[i]);
    LoopCandidate& c = loops_[node_loop_[i]];
    if (edge && c.edge_id < 0) {
      const loop::LoopResult& r = c.result;
      c.edge_id =
          optimizer_->AddEdge(r.match_id, r.query_id, r.T_m_q, r.information, EdgeKind::kLoop);
      changed = true;
    } else if (!edge && c.edge_id >= 0) {
      optimizer_->RemoveEdge(c.edge_id);
      c.edge_id = -1;
      changed = true;
    }
  }
  // Rule 5: the odometry information follows the drift the kept loops show (10 % hysteresis).
  const double scale = acceptance_.odometry_scale();
  if (std::abs(std::log(scale / odometry_scale_)) >= std::log(1.1)) {
    optimizer_->ScaleInformation(EdgeKind::kOdometry, scale / odometry_scale_);
    odometry_scale_ = scale;
    changed = true;
  }
  return changed;
}

bool Pipeline::DecideLoop(const LoopAcceptance::LoopState& s, std::size_t index) {
  LoopCandidate& c = loops_[index];
  c.chi2 = s.chi2;
  const std::string with_drift = " with " + Fixed(acceptance_.drift().pct, 2) + " % drift";
  if (s.verdict == LoopAcceptance::Verdict::kInconsistent) {
    c.decision = LoopDecision::kRejectedConsistency;
    c.reason = "inconsistent with the other loops: consistent with " +
               std::to_string(s.kept_neighbours) + " of the " + std::to_string(acceptance_.kept()) +
               " kept loops";
    return false;
  }
  if (s.verdict == LoopAcceptance::Verdict::kOffDrift) {
    c.decision = LoopDecision::kRejectedOdometry;
    c.reason = "off the drift its consistent set shows: odometry chi2 " + Fixed(c.chi2, 1) + " > " +
               Fixed(settings_.pipeline.odometry_chi2, 2) + with_drift + " (correction " +
               Fixed(c.correction_m, 3) + " m, " + Fixed(c.correction_deg, 2) + " deg)";
    return false;
  }
  // Kept: the backend decides (UpdateDecisions appends its word after the next solve).
  std::string& base = base_reason_[index];
  base = "kept: consistent with the " + std::to_string(s.kept_neighbours) + " other kept loops" +
         (s.check ? "; odometry chi2 " + Fixed(c.chi2, 2) + with_drift
                  : std::string("; joins tracking segments (no odometry between)"));
  if (c.edge_id >= 0 && c.decision == LoopDecision::kAccepted) {
    c.reason = base + ", kept by the backend";
  }
  return true;
}

void Pipeline::Optimise() {
  const Stopwatch watch;
  last_summary_ = optimizer_->Optimize();
  timer_.Add("backend", watch.ElapsedMs());
  ++optimisations_;
  solution_.clear();
  for (const auto& [id, node] : optimizer_->graph().nodes)
    solution_[id] = node.T_w_k;
  UpdateDecisions();
}

void Pipeline::UpdateDecisions() {
  std::map<std::int64_t, const backend::RejectedLoop*> rejected;
  for (const backend::RejectedLoop& r : last_summary_->rejected_loops)
    rejected[r.edge_id] = &r;
  for (LoopCandidate& c : loops_) {
    if (c.edge_id < 0) continue;
    const auto it = rejected.find(c.edge_id);
    if (it != rejected.end()) {
      c.decision = LoopDecision::kRejectedBackend;
      c.reason = "backend outlier rejection: " + it->second->reason;
      continue;
    }
    c.decision = LoopDecision::kAccepted;
    c.reason = base_reason_[static_cast<std::size_t>(&c - loops_.data())] + ", kept by the backend";
  }
}

void Pipeline::Finish() {
  for (const LoopCandidate& c : loops_) {
    if (c.edge_id >= 0) {
      Optimise();
      return;
    }
  }
}

std::map<std::int64_t, Pose> Pipeline::KeyframePoses() const {
  std::map<std::int64_t, Pose> out;
  for (const KeyframeNode& k : keyframes_) {
    const auto it = solution_.find(k.id);
    if (it != solution_.end()) {
      out[k.id] = it->second;
    } else if (k.id > 0 && keyframes_[static_cast<std::size_t>(k.id - 1)].segment == k.segment &&
               !SamePose(out[k.id - 1],
                         keyframes_[static_cast<std::size_t>(k.id - 1)].T_w_c_odometry)) {
      const KeyframeNode& prev = keyframes_[static_cast<std::size_t>(k.id - 1)];
      out[k.id] = out[prev.id] * prev.T_w_c_odometry.Inverse() * k.T_w_c_odometry;
    } else {
      out[k.id] = k.T_w_c_odometry;
    }
  }
  return out;
}

furrow::Trajectory Pipeline::FrameTrajectory(const std::map<std::int64_t, Pose>& T_w_k) const {
  std::map<std::int64_t, Pose> poses = KeyframePoses();
  for (const auto& [id, pose] : T_w_k)
    poses[id] = pose;
  furrow::Trajectory out;
  out.reserve(frames_.size());
  for (const FrameRecord& f : frames_) {
    if (!f.T_w_c_odometry) continue;
    const Pose& kf = poses.at(f.keyframe_id);
    const Pose& odo = keyframes_[static_cast<std::size_t>(f.keyframe_id)].T_w_c_odometry;
    // A keyframe the loops did not move keeps its frames' odometry poses bit for bit.
    out.push_back({f.t_s, SamePose(kf, odo) ? *f.T_w_c_odometry : kf * f.T_kf_c});
  }
  return out;
}

furrow::Trajectory Pipeline::Trajectory() const {
  return FrameTrajectory({});
}

furrow::Trajectory Pipeline::OdometryTrajectory() const {
  furrow::Trajectory out;
  out.reserve(frames_.size());
  for (const FrameRecord& f : frames_) {
    if (f.T_w_c_odometry) out.push_back({f.t_s, *f.T_w_c_odometry});
  }
  return out;
}

}  // namespace furrow::slam

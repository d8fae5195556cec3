// The keyframe sources and the detector run of `furrow loops` (loop_keyframes.hpp).
#include "furrow/slam/loop_keyframes.hpp"

#include <algorithm>
#include <cmath>

#include "furrow/core/errors.hpp"
#include "furrow/frontend/odometry.hpp"
#include "furrow/frontend/rectification.hpp"
#include "furrow/loop/detector.hpp"

namespace furrow::slam {
namespace {

/// faithful/mono windows: `frames` at 10 Hz rescaled to the keyframe rate, at least `least`.
int Rescaled(int frames, double keyframes_per_s, int least) {
  return std::max(least, static_cast<int>(std::lround(frames * keyframes_per_s / 10.0)));
}

}  // namespace

frontend::StereoFeatures FrameFeatures(const StereoFrame& frame, const StereoCamera& camera,
                                       const frontend::FrontendConfig& config) {
  const frontend::StereoFeatureSets sets =
      frontend::ExtractOrbStereo(frame.left, frame.right, config.orb, /*parallel=*/false);
  return frontend::MatchStereo(sets.left, sets.right, frame.left, frame.right, camera,
                               config.stereo);
}

std::vector<KeyframeRecord> OdometryKeyframes(const FrameSource& frames,
                                              const std::vector<std::optional<Pose>>& gt,
                                              const frontend::FrontendConfig& config,
                                              const ProgressFn& progress) {
  frontend::Odometry odometry(frames.Camera(), config);
  std::vector<KeyframeRecord> out;
  for (std::size_t i = 0; i < frames.Size(); ++i) {
    frontend::TrackResult r = odometry.Track(frames.Frame(i));
    if (progress) progress(i + 1, frames.Size());
    if (!r.keyframe) continue;
    KeyframeRecord kf;
    kf.id = static_cast<std::int64_t>(out.size());
    kf.frame_index = i;
    kf.t_s = r.keyframe->t_s;
    kf.T_w_c_gt = gt[i];
    kf.features = std::move(r.keyframe->features);
    out.push_back(std::move(kf));
  }
  return out;
}

std::vector<std::size_t> SelectByGroundTruth(const std::vector<std::optional<Pose>>& gt,
                                             double step_m, double step_deg) {
  std::vector<std::size_t> chosen;
  std::optional<Pose> last;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (!gt[i]) continue;
    if (last) {
      const Pose motion = last->Inverse() * *gt[i];
      if (motion.translation().norm() < step_m && motion.AngleRad() < step_deg * M_PI / 180.0) {
        continue;
      }
    }
    chosen.push_back(i);
    last = gt[i];
  }
  return chosen;
}

std::vector<KeyframeRecord> GroundTruthKeyframes(const FrameSource& frames,
                                                 const std::vector<std::optional<Pose>>& gt,
                                                 const frontend::FrontendConfig& config,
                                                 const ProgressFn& progress) {
  const std::vector<std::size_t> chosen = SelectByGroundTruth(gt, 0.5, 10.0);
  // The odometry's calibration health, on these keyframes: the right images corrected as the
  // frontend would.
  frontend::RectificationMonitor rectification(frames.Camera(), config.rectification);
  std::vector<KeyframeRecord> out;
  for (std::size_t i : chosen) {
    StereoFrame frame = frames.Frame(i);
    frame.right = rectification.Correct(frame.right);
    KeyframeRecord kf;
    kf.id = static_cast<std::int64_t>(out.size());
    kf.frame_index = i;
    kf.t_s = frame.t_s;
    kf.T_w_c_gt = gt[i];
    kf.features = FrameFeatures(frame, frames.Camera(), config);
    rectification.AddKeyframe(frame.left, frame.right, kf.features, static_cast<long>(i));
    out.push_back(std::move(kf));
    if (progress) progress(out.size(), chosen.size());
  }
  return out;
}

loop::LoopConfig EffectiveLoopConfig(loop::LoopConfig loop, const frontend::FrontendConfig& fe,
                                     double keyframes_per_s) {
  loop.geometry.scale_factor = fe.orb.scale_factor;
  if (loop.mode == loop::Mode::kImproved) return loop;
  loop::RetrievalConfig& r = loop.retrieval;
  r.dislocal_frames = Rescaled(r.dislocal_frames, keyframes_per_s, 1);
  r.max_intragroup_gap_frames = Rescaled(r.max_intragroup_gap_frames, keyframes_per_s, 2);
  r.min_island_span_frames = Rescaled(r.min_island_span_frames, keyframes_per_s, 1);
  r.max_group_gap_frames = Rescaled(r.max_group_gap_frames, keyframes_per_s, 2);
  r.max_query_gap_frames = Rescaled(r.max_query_gap_frames, keyframes_per_s, 1);
  return loop;
}

std::vector<loop::LoopResult> DetectLoops(const std::vector<KeyframeRecord>& keyframes,
                                          const vocab::Vocabulary& vocabulary,
                                          const StereoCamera& camera,
                                          const loop::LoopConfig& config,
                                          const ProgressFn& progress) {
  loop::Detector detector(vocabulary, camera, config);
  std::vector<loop::LoopResult> results;
  results.reserve(keyframes.size());
  for (const KeyframeRecord& kf : keyframes) {
    results.push_back(detector.Process(kf.id, kf.t_s, kf.features));
    if (progress) progress(results.size(), keyframes.size());
  }
  return results;
}

}  // namespace furrow::slam

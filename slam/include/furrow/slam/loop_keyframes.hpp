// Loop detection alone (`furrow loops`): keyframes of a log, either from the frontend's odometry
// or chosen from the ground truth every 0.5 m or 10 degrees (the paper's VPR protocol) with the
// frontend's ORB + stereo matching, then the loop detector over them; and the faithful/mono frame
// counts rescaled to the keyframe rate. No I/O: frames come from a FrameSource, progress goes to
// an optional callback.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "furrow/core/frame.hpp"
#include "furrow/core/progress.hpp"
#include "furrow/frontend/config.hpp"
#include "furrow/frontend/features.hpp"
#include "furrow/loop/config.hpp"
#include "furrow/loop/result.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::slam {

struct KeyframeRecord {
  std::int64_t id = 0;          ///< 0, 1, ... in time order
  std::size_t frame_index = 0;  ///< index of its frame in the log
  double t_s = 0.0;
  std::optional<Pose> T_w_c_gt;  ///< ground truth of its left camera, when known
  frontend::StereoFeatures features;
};

/// Stereo-matched ORB features of one frame, as a frontend keyframe holds them.
frontend::StereoFeatures FrameFeatures(const StereoFrame& frame, const StereoCamera& camera,
                                       const frontend::FrontendConfig& config);

/// Keyframes of the frontend's odometry over every frame.
std::vector<KeyframeRecord> OdometryKeyframes(const FrameSource& frames,
                                              const std::vector<std::optional<Pose>>& gt,
                                              const frontend::FrontendConfig& config,
                                              const ProgressFn& progress = {});

/// Frames whose ground truth moved step_m or turned step_deg since the last chosen one (the
/// first covered frame starts). Frames without ground truth are skipped.
std::vector<std::size_t> SelectByGroundTruth(const std::vector<std::optional<Pose>>& gt,
                                             double step_m, double step_deg);
/// The features of those frames (0.5 m / 10 deg), their right images corrected for the stereo
/// rectification residual as the odometry does (config.rectification, measured on them).
std::vector<KeyframeRecord> GroundTruthKeyframes(const FrameSource& frames,
                                                 const std::vector<std::optional<Pose>>& gt,
                                                 const frontend::FrontendConfig& config,
                                                 const ProgressFn& progress = {});

/// The loop config the command runs: geometry.scale_factor from the frontend's ORB pyramid;
/// in faithful and mono modes the *_frames counts, given at 10 Hz like the released demo, are
/// rescaled to `keyframes_per_s` so the windows span the same time.
loop::LoopConfig EffectiveLoopConfig(loop::LoopConfig loop, const frontend::FrontendConfig& fe,
                                     double keyframes_per_s);

/// The detector over the keyframes, one result each.
std::vector<loop::LoopResult> DetectLoops(const std::vector<KeyframeRecord>& keyframes,
                                          const vocab::Vocabulary& vocabulary,
                                          const StereoCamera& camera,
                                          const loop::LoopConfig& config,
                                          const ProgressFn& progress = {});

}  // namespace furrow::slam

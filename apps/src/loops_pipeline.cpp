// The pipeline of `furrow loops`: keyframes, vocabulary, the detector (loops_pipeline.hpp).
#include "loops_pipeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "furrow/core/errors.hpp"
#include "furrow/frontend/odometry.hpp"
#include "furrow/loop/detector.hpp"

namespace furrow::apps::loops {
namespace {

using Clock = std::chrono::steady_clock;

/// One line rewritten in place on a terminal (stderr); silent when stderr is not one.
class Progress {
 public:
  Progress(const char* what, std::size_t total)
      : what_(what), total_(total), tty_(::isatty(STDERR_FILENO) != 0) {}
  void Step(std::size_t done) const {
    if (!tty_ || (done % 10 != 0 && done != total_)) return;
    const double s = std::max(1e-9, std::chrono::duration<double>(Clock::now() - start_).count());
    const double rate = static_cast<double>(done) / s;
    std::fprintf(stderr, "\rloops: %s %zu/%zu, %.1f/s, ETA %.0f s   ", what_, done, total_, rate,
                 static_cast<double>(total_ - done) / rate);
  }
  ~Progress() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  const char* what_;
  std::size_t total_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
};

/// faithful/mono windows: `frames` at 10 Hz rescaled to the keyframe rate, at least `least`.
int Rescaled(int frames, double keyframes_per_s, int least) {
  return std::max(least, static_cast<int>(std::lround(frames * keyframes_per_s / 10.0)));
}

}  // namespace

std::vector<std::optional<Pose>> GroundTruthPerFrame(const Dataset& dataset) {
  std::vector<std::optional<Pose>> out(dataset.Size());
  if (!dataset.GroundTruth()) return out;
  const Trajectory& gt = *dataset.GroundTruth();
  std::size_t j = 0;
  for (std::size_t i = 0; i < dataset.Size(); ++i) {
    const double t = dataset.Stamp(i);
    while (j < gt.size() && gt[j].t_s < t - 1e-6)
      ++j;
    if (j < gt.size() && std::abs(gt[j].t_s - t) <= 1e-6) out[i] = gt[j].pose;
  }
  return out;
}

frontend::StereoFeatures FrameFeatures(const StereoFrame& frame, const StereoCamera& camera,
                                       const frontend::FrontendConfig& config) {
  const frontend::StereoFeatureSets sets =
      frontend::ExtractOrbStereo(frame.left, frame.right, config.orb, /*parallel=*/false);
  return frontend::MatchStereo(sets.left, sets.right, frame.left, frame.right, camera,
                               config.stereo);
}

std::vector<KeyframeRecord> OdometryKeyframes(const Dataset& dataset,
                                              const std::vector<std::optional<Pose>>& gt,
                                              const frontend::FrontendConfig& config) {
  frontend::Odometry odometry(dataset.Camera(), config);
  std::vector<KeyframeRecord> out;
  Progress progress("frontend, frame", dataset.Size());
  for (std::size_t i = 0; i < dataset.Size(); ++i) {
    frontend::TrackResult r = odometry.Track(dataset.Frame(i));
    progress.Step(i + 1);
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

std::vector<KeyframeRecord> GroundTruthKeyframes(const Dataset& dataset,
                                                 const std::vector<std::optional<Pose>>& gt,
                                                 const frontend::FrontendConfig& config) {
  const std::vector<std::size_t> chosen = SelectByGroundTruth(gt, 0.5, 10.0);
  std::vector<KeyframeRecord> out;
  Progress progress("features, keyframe", chosen.size());
  for (std::size_t i : chosen) {
    const StereoFrame frame = dataset.Frame(i);
    KeyframeRecord kf;
    kf.id = static_cast<std::int64_t>(out.size());
    kf.frame_index = i;
    kf.t_s = frame.t_s;
    kf.T_w_c_gt = gt[i];
    kf.features = FrameFeatures(frame, dataset.Camera(), config);
    out.push_back(std::move(kf));
    progress.Step(out.size());
  }
  return out;
}

std::string ResolveVocabulary(const std::string& option) {
  std::string path = option, source = "--vocab";
  if (path.empty()) {
    const char* env = std::getenv("FURROW_VOCAB");
    if (env != nullptr && *env != '\0') {
      path = env, source = "$FURROW_VOCAB";
    } else {
      path = FURROW_DEFAULT_VOCAB, source = "the default vocabulary";
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, "",
                     "vocabulary not found (" + source +
                         "); give --vocab FILE or set FURROW_VOCAB (furrow vocab train makes one)");
  }
  return path;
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
                                          const loop::LoopConfig& config) {
  loop::Detector detector(vocabulary, camera, config);
  std::vector<loop::LoopResult> results;
  results.reserve(keyframes.size());
  Progress progress("loop detection, keyframe", keyframes.size());
  for (const KeyframeRecord& kf : keyframes) {
    results.push_back(detector.Process(kf.id, kf.t_s, kf.features));
    progress.Step(results.size());
  }
  return results;
}

}  // namespace furrow::apps::loops

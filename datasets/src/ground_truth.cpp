#include <algorithm>
#include <cmath>

#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/datasets/trajectory_io.hpp"

namespace furrow::datasets::detail {
namespace {

constexpr double kSameStampS = 1e-6;

/// Pose of `samples` at t, or nullopt when t is not covered (see InterpolateAt).
std::optional<Pose> PoseAt(const Trajectory& samples, double t, double max_dt_s) {
  const auto after = std::lower_bound(samples.begin(), samples.end(), t,
                                      [](const StampedPose& s, double v) { return s.t_s < v; });
  if (after != samples.end() && after->t_s - t <= kSameStampS) return after->pose;
  if (after == samples.begin()) return std::nullopt;
  const auto before = std::prev(after);
  if (t - before->t_s <= kSameStampS) return before->pose;
  if (after == samples.end()) return std::nullopt;
  if (t - before->t_s > max_dt_s || after->t_s - t > max_dt_s) return std::nullopt;
  const double s = (t - before->t_s) / (after->t_s - before->t_s);
  return Pose::Interpolate(before->pose, after->pose, s);
}

}  // namespace

Trajectory InterpolateAt(const Trajectory& samples, const std::vector<double>& stamps,
                         double max_dt_s) {
  Trajectory out;
  for (double t : stamps) {
    if (const auto pose = PoseAt(samples, t, max_dt_s)) out.push_back({t, *pose});
  }
  return out;
}

void WarnUncovered(const std::string& path, std::size_t covered, std::size_t frames,
                   std::vector<std::string>* warnings) {
  if (covered == frames) return;
  if (covered == 0) {
    throw InputError(path, "",
                     "ground truth covers none of the " + std::to_string(frames) +
                         " frames: no stamp is near a frame's (check its clock and units)");
  }
  warnings->push_back("ground truth " + path + " covers " + std::to_string(covered) + " of " +
                      std::to_string(frames) + " frames; the others have no ground-truth pose");
}

Trajectory LoadGroundTruth(const std::string& path, const Pose& T_x_crect,
                           const std::vector<double>& stamps, double max_dt_s,
                           std::vector<std::string>* warnings) {
  RequireFile(path, "ground-truth file");
  const TrajectoryFormat format = DetectTrajectoryFormat(path);
  Trajectory poses = ReadTrajectory(path, format);
  for (StampedPose& p : poses)
    p.pose = p.pose * T_x_crect;
  if (format != TrajectoryFormat::kKitti) {
    Trajectory at_frames = InterpolateAt(poses, stamps, max_dt_s);
    WarnUncovered(path, at_frames.size(), stamps.size(), warnings);
    return at_frames;
  }
  if (poses.size() != stamps.size()) {
    throw InputError(path, "",
                     "holds " + std::to_string(poses.size()) + " KITTI poses for " +
                         std::to_string(stamps.size()) + " frames: need one pose per frame");
  }
  for (std::size_t i = 0; i < stamps.size(); ++i)
    poses[i].t_s = stamps[i];
  return poses;
}

}  // namespace furrow::datasets::detail

namespace furrow::datasets {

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

}  // namespace furrow::datasets

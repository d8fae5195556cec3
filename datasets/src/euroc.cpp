// EuRoC ASL folder: mav0/cam{0,1}/data.csv + data/*.png + sensor.yaml. Frames are paired by
// stamp, rectified with OpenCV from the two sensor.yaml files; ground truth (body or cam0 frame)
// is expressed for the rectified left camera: T_w_crect = T_w_c0 * T_c0_crect.
#include <cmath>
#include <filesystem>

#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/core/format.hpp"
#include "furrow/datasets/trajectory_io.hpp"
#include "text.hpp"

namespace furrow::datasets {
namespace {

namespace fs = std::filesystem;

struct StampedFile {
  double t_s = 0.0;
  std::string path;
};

/// Reads `#timestamp [ns],filename` lines; stamps must increase.
std::vector<StampedFile> ReadCameraCsv(const fs::path& cam_folder) {
  const std::string csv = cam_folder / "data.csv";
  detail::RequireFile(csv, "EuRoC camera list");
  std::vector<StampedFile> files;
  for (const detail::TextLine& line : detail::ReadDataLines(csv)) {
    const auto fields = detail::SplitFields(line.text, ',');
    if (fields.size() != 2) {
      throw InputError(
          csv, detail::LineLocation(line.number),
          "expected `timestamp [ns],filename`, got " + std::to_string(fields.size()) + " fields");
    }
    const double t_s = detail::ParseNanoseconds(fields[0], csv, line.number);
    if (!files.empty() && !(t_s > files.back().t_s)) {
      throw InputError(
          csv, detail::LineLocation(line.number),
          "stamp " + Excerpt(fields[0]) + " is not after the previous one: stamps must increase");
    }
    files.push_back({t_s, cam_folder / "data" / fields[1]});
  }
  return files;
}

void WarnUnpaired(const std::vector<double>& unpaired, const std::string& camera,
                  const std::string& other, double max_dt_s, std::vector<std::string>* warnings) {
  if (unpaired.empty()) return;
  warnings->push_back(std::to_string(unpaired.size()) + " " + camera + " frame(s) have no " +
                      other + " frame within " + Shortest(max_dt_s) +
                      " s and are skipped (first at t = " + Fixed(unpaired[0], 6) + " s)");
}

/// Pairs left and right frames whose stamps differ by at most max_dt_s (both lists sorted).
std::vector<detail::FrameFiles> PairByStamp(const std::vector<StampedFile>& left,
                                            const std::vector<StampedFile>& right, double max_dt_s,
                                            std::vector<std::string>* warnings) {
  std::vector<detail::FrameFiles> frames;
  std::vector<double> lonely_left, lonely_right;
  std::size_t i = 0, j = 0;
  while (i < left.size() && j < right.size()) {
    const double dt = right[j].t_s - left[i].t_s;
    if (std::abs(dt) <= max_dt_s) {
      frames.push_back({left[i].t_s, left[i].path, right[j].path});
      ++i;
      ++j;
    } else if (dt > 0.0) {
      lonely_left.push_back(left[i++].t_s);
    } else {
      lonely_right.push_back(right[j++].t_s);
    }
  }
  for (; i < left.size(); ++i)
    lonely_left.push_back(left[i].t_s);
  for (; j < right.size(); ++j)
    lonely_right.push_back(right[j].t_s);
  WarnUnpaired(lonely_left, "cam0", "cam1", max_dt_s, warnings);
  WarnUnpaired(lonely_right, "cam1", "cam0", max_dt_s, warnings);
  return frames;
}

/// The raw rig of the two sensor.yaml files, and T_B_c0.
config::RawStereoRig ReadSensors(const fs::path& root, Pose* T_B_c0) {
  const std::string file0 = root / "cam0" / "sensor.yaml", file1 = root / "cam1" / "sensor.yaml";
  detail::RequireFile(file0, "EuRoC sensor file");
  detail::RequireFile(file1, "EuRoC sensor file");
  config::RawStereoRig rig;
  int width1 = 0, height1 = 0;
  Pose T_B_c1;
  rig.left = config::LoadEurocSensor(file0, &rig.width, &rig.height, T_B_c0);
  rig.right = config::LoadEurocSensor(file1, &width1, &height1, &T_B_c1);
  if (width1 != rig.width || height1 != rig.height) {
    throw InputError(file1, "key resolution",
                     "cam1 is " + detail::SizeText({width1, height1}) + " but cam0 is " +
                         detail::SizeText({rig.width, rig.height}));
  }
  rig.T_left_right = T_B_c0->Inverse() * T_B_c1;
  return rig;
}

std::optional<Trajectory> EurocGroundTruth(const fs::path& root, const DatasetOptions& options,
                                           const Pose& T_B_c0, const detail::StereoSetup& setup,
                                           const std::vector<double>& stamps,
                                           std::vector<std::string>* warnings) {
  std::string path = options.ground_truth;
  bool body = options.ground_truth_frame == GroundTruthFrame::kBody;
  if (path.empty()) {
    const fs::path own = root / "state_groundtruth_estimate0" / "data.csv";
    if (!fs::exists(own)) return std::nullopt;
    path = own;
    body = true;
  }
  const Pose T_x_crect = body ? T_B_c0 * setup.T_c0_crect() : setup.T_c0_crect();
  return detail::LoadGroundTruth(path, T_x_crect, stamps, options.config.gt_max_dt_s, warnings);
}

}  // namespace

std::unique_ptr<Dataset> OpenEuroc(const std::string& path, const DatasetOptions& options) {
  using namespace detail;
  RequireFolder(path, "EuRoC folder");
  const fs::path root =
      fs::is_directory(fs::path(path) / "mav0") ? fs::path(path) / "mav0" : fs::path(path);
  RequireFolder(root / "cam0", "EuRoC cam0 folder");
  RequireFolder(root / "cam1", "EuRoC cam1 folder");

  DatasetContents c;
  c.kind = "euroc";
  c.path = path;
  c.frames = PairByStamp(ReadCameraCsv(root / "cam0"), ReadCameraCsv(root / "cam1"),
                         options.config.max_pair_dt_s, &c.warnings);
  RequireFrames(c.frames, root / "cam0" / "data.csv");

  Pose T_B_c0;
  const config::RawStereoRig rig = ReadSensors(root, &T_B_c0);
  const double alpha = options.config.rectify_alpha;
  c.setup = options.calibration.empty()
                ? RectifyRig(rig, alpha, root / "cam1" / "sensor.yaml", "T_BS")
                : LoadCameraFile(options.calibration, alpha);
  c.ground_truth =
      EurocGroundTruth(root, options, T_B_c0, c.setup, StampsOf(c.frames), &c.warnings);
  return MakeDataset(std::move(c));
}

}  // namespace furrow::datasets

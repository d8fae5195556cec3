// KITTI odometry sequence: image_0/ (left), image_1/ (right), times.txt, calib.txt with the
// rectified projection matrices P0, P1; ground truth poses/NN.txt given by path.
#include <algorithm>
#include <array>
#include <filesystem>

#include "common.hpp"
#include "furrow/core/errors.hpp"
#include "text.hpp"

namespace furrow::datasets {
namespace {

using Projection = std::array<double, 12>;

/// The 12 numbers of line `key:` in calib.txt.
Projection ProjectionRow(const std::vector<detail::TextLine>& lines, const std::string& key,
                         const std::string& file) {
  const auto values = detail::KeyNumbers(lines, key, 12, file);
  if (!values) throw InputError(file, "key " + key, "missing projection matrix");
  Projection P;
  std::copy(values->begin(), values->end(), P.begin());
  return P;
}

StereoCamera ReadKittiCalib(const std::string& file, const cv::Size& size) {
  detail::RequireFile(file, "KITTI calibration");
  const auto lines = detail::ReadDataLines(file);
  const Projection P0 = ProjectionRow(lines, "P0", file);
  const Projection P1 = ProjectionRow(lines, "P1", file);
  if (P1[0] <= 0.0) throw InputError(file, "key P1", "P1[0] (fx) must be positive");
  if (P1[3] == 0.0) throw InputError(file, "key P1", "zero baseline (P1[3] = 0)");
  StereoCamera camera;
  camera.fx = P0[0];
  camera.cx = P0[2];
  camera.fy = P0[5];
  camera.cy = P0[6];
  camera.baseline_m = -P1[3] / P1[0];
  camera.width = size.width;
  camera.height = size.height;
  detail::RequireValidCamera(camera, file);
  return camera;
}

}  // namespace

std::unique_ptr<Dataset> OpenKitti(const std::string& path, const DatasetOptions& options) {
  namespace fs = std::filesystem;
  using namespace detail;
  RequireFolder(path, "KITTI sequence folder");
  const fs::path root(path);
  const std::string left = root / "image_0", right = root / "image_1";
  RequireFolder(left, "left image folder");
  RequireFolder(right, "right image folder");

  DatasetContents c;
  c.kind = "kitti";
  c.path = path;
  c.frames = PairByName(ListImages(left), ListImages(right), left, right);
  AssignStamps(root / "times.txt", &c.frames);
  RequireFrames(c.frames, left);

  if (options.calibration.empty()) {
    c.setup.camera = ReadKittiCalib(root / "calib.txt", ImageSize(c.frames.front().left));
  } else {
    c.setup = LoadCameraFile(options.calibration, options.config.rectify_alpha);
  }
  if (!options.ground_truth.empty()) {
    c.ground_truth = LoadGroundTruth(options.ground_truth, c.setup.T_c0_crect(), StampsOf(c.frames),
                                     options.config.gt_max_dt_s, &c.warnings);
  }
  return MakeDataset(std::move(c));
}

}  // namespace furrow::datasets

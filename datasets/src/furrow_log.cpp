// furrow log: left/NNNNNN.png, right/NNNNNN.png, times.txt, calib.yaml (rectified camera),
// optional groundtruth.txt (TUM, T_w_c of the left camera).
#include <filesystem>

#include "common.hpp"

namespace furrow::datasets {

std::unique_ptr<Dataset> OpenFurrowLog(const std::string& path, const DatasetOptions& options) {
  namespace fs = std::filesystem;
  using namespace detail;
  RequireFolder(path, "furrow log folder");
  const fs::path root(path);
  const std::string left = root / "left", right = root / "right";
  RequireFolder(left, "left image folder");
  RequireFolder(right, "right image folder");

  DatasetContents c;
  c.kind = "furrow-log";
  c.path = path;
  c.frames = PairByName(ListImages(left), ListImages(right), left, right);
  AssignStamps(root / "times.txt", &c.frames);
  RequireFrames(c.frames, left);

  const std::string calib =
      options.calibration.empty() ? std::string(root / "calib.yaml") : options.calibration;
  c.setup = LoadCameraFile(calib, options.config.rectify_alpha);

  std::string gt = options.ground_truth;
  if (gt.empty() && fs::exists(root / "groundtruth.txt")) gt = root / "groundtruth.txt";
  if (!gt.empty()) {
    c.ground_truth = LoadGroundTruth(gt, c.setup.T_c0_crect(), StampsOf(c.frames),
                                     options.config.gt_max_dt_s, &c.warnings);
  }
  return MakeDataset(std::move(c));
}

}  // namespace furrow::datasets

#include <opencv2/imgproc.hpp>

#include "common.hpp"
#include "furrow/core/errors.hpp"

namespace furrow::datasets::detail {
namespace {

/// Frames stored as image files; rectified on load when the setup says so.
class ImageDataset final : public Dataset {
 public:
  explicit ImageDataset(DatasetContents contents) : c_(std::move(contents)) {}

  std::string Kind() const override { return c_.kind; }
  const std::string& Path() const override { return c_.path; }
  std::size_t Size() const override { return c_.frames.size(); }
  double Stamp(std::size_t i) const override { return At(i).t_s; }
  const StereoCamera& Camera() const override { return c_.setup.camera; }
  const std::optional<Trajectory>& GroundTruth() const override { return c_.ground_truth; }
  const std::vector<std::string>& Warnings() const override { return c_.warnings; }

  StereoFrame Frame(std::size_t i) const override {
    const FrameFiles& files = At(i);
    const auto& rect = c_.setup.rectification;
    const cv::Size size =
        rect ? rect->raw_size : cv::Size(c_.setup.camera.width, c_.setup.camera.height);
    StereoFrame frame;
    frame.index = i;
    frame.t_s = files.t_s;
    frame.left = LoadGray(files.left, size);
    frame.right = LoadGray(files.right, size);
    if (!rect) return frame;
    cv::Mat left, right;
    cv::remap(frame.left, left, rect->left_map1, rect->left_map2, cv::INTER_LINEAR);
    cv::remap(frame.right, right, rect->right_map1, rect->right_map2, cv::INTER_LINEAR);
    frame.left = left;
    frame.right = right;
    return frame;
  }

 private:
  const FrameFiles& At(std::size_t i) const {
    FURROW_CHECK(i < c_.frames.size(), "frame index out of range");
    return c_.frames[i];
  }

  DatasetContents c_;
};

}  // namespace

std::unique_ptr<Dataset> MakeDataset(DatasetContents contents) {
  RequireFrames(contents.frames, contents.path);
  return std::make_unique<ImageDataset>(std::move(contents));
}

}  // namespace furrow::datasets::detail

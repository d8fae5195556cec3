// Records that flow between modules (ARCHITECTURE.md "Data flow"): a rectified stereo frame
// (and, through trajectory.hpp, timestamped poses), and the interface of a sequence of them that
// loads one frame at a time (a dataset reader), so that the system never depends on the readers.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "furrow/core/pose.hpp"
#include "furrow/core/stereo_camera.hpp"
#include "furrow/core/trajectory.hpp"

namespace furrow {

/// One rectified stereo frame, 8-bit gray, from a dataset reader.
struct StereoFrame {
  std::size_t index = 0;  ///< position in the sequence, from 0
  double t_s = 0.0;       ///< timestamp, seconds
  cv::Mat left;           ///< CV_8UC1, rectified left image
  cv::Mat right;          ///< CV_8UC1, rectified right image
};

/// Frames of a log in order, loaded on demand (datasets::Dataset implements it).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual std::size_t Size() const = 0;
  /// Loads frame i (0 <= i < Size()); may throw InputError for unreadable image data.
  virtual StereoFrame Frame(std::size_t i) const = 0;
  /// Rectified camera of the frames Frame() returns.
  virtual const StereoCamera& Camera() const = 0;
};

}  // namespace furrow

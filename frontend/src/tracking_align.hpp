// Sub-pixel patch alignment for tracking: where does the patch around a keyframe pixel appear
// in the current image (or the left patch in the right image)? Inverse-compositional
// Lucas-Kanade on a translation, an affine warp or a homography, with the patches normalised
// for brightness offset and gain, started from a match or a projection.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

namespace furrow::frontend::internal {

enum class WarpModel {
  kHorizontal,   ///< translation along the row (a rectified stereo pair)
  kTranslation,  ///< 2 parameters
  kAffine,       ///< 6 parameters
  kHomography,   ///< 8 parameters: a planar patch seen from two views, without the bias an
                 ///< affine fit has when the image motion varies quadratically (ground plane)
};

struct AlignOptions {
  int half_window = 5;         ///< patch half size, pixels (patch is 2 h + 1 square)
  int iterations = 10;         ///< Lucas-Kanade iterations at most
  double min_update_px = 0.0;  ///< stop once an update moves the centre less, pixels
  double min_ncc = 0.8;        ///< normalised cross-correlation the aligned patch must reach
  double max_shift = 2.0;      ///< allowed distance of the centre from the start, pixels
  WarpModel model = WarpModel::kTranslation;
  double initial_scale = 1.0;  ///< starting scale of the warp (predicted zoom)
  bool remove_ramp = false;    ///< also ignore a linear brightness gradient across the patch
  /// kTranslation only: reject patches whose gradient normal matrix has eigenvalues min / max
  /// below this (an edge: its along-edge position is undetermined). 0 accepts any.
  double min_isotropy = 0.0;
};

struct AlignBuffers;  // tracking_align.cpp

/// Buffers AlignPatch reuses from call to call (nothing in them carries over between calls):
/// one per sequence of calls, owned by the caller, never shared between threads.
class AlignScratch {
 public:
  AlignScratch();
  ~AlignScratch();
  AlignScratch(const AlignScratch&) = delete;
  AlignScratch& operator=(const AlignScratch&) = delete;
  AlignBuffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<AlignBuffers> buffers_;
};

/// Position in `cur` (8-bit gray) of the patch of `ref` centred at ref_uv, searched from
/// init_uv; nullopt when the patch leaves an image, lacks texture, diverges or does not match.
/// `scratch` (may be null: buffers of its own) saves allocations over many calls.
std::optional<Eigen::Vector2d> AlignPatch(const cv::Mat& ref, const Eigen::Vector2d& ref_uv,
                                          const cv::Mat& cur, const Eigen::Vector2d& init_uv,
                                          const AlignOptions& options,
                                          AlignScratch* scratch = nullptr);

}  // namespace furrow::frontend::internal

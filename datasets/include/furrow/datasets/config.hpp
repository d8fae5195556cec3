// Config of the dataset readers (YAML section `dataset`): stamp tolerances, rectification, ground
// truth interpolation. Plain data with inline defaults; config/ fills it from YAML. Its YAML keys
// (key, unit, range, one-line doc) are declared once, by DatasetFields(), defined in
// datasets/src/config_fields.cpp.
#pragma once

#include <vector>

#include "furrow/core/config_fields.hpp"

namespace furrow::datasets {

struct DatasetConfig {
  double max_pair_dt_s = 0.002;  ///< EuRoC, bags: largest left/right stamp difference to pair, s
  double rectify_alpha =
      0.0;  ///< EuRoC: stereoRectify free scaling (0 crops to valid pixels, 1 keeps all)
  double gt_max_dt_s =
      0.02;  ///< ground truth: largest gap to interpolate a pose at a frame stamp, seconds
  /// Bags: the same for ground truth from a topic (GNSS gives 1-10 Hz), seconds.
  double bag_gt_max_dt_s = 0.25;
  /// KITTI raw: the same for ground truth from the OXTS records (10 Hz synced, 100 Hz raw), s.
  double oxts_max_dt_s = 0.15;
  /// Bags: NavSatFix fixes with a lower status are left out (-1 no fix, 0 fix, 1 SBAS, 2 GBAS).
  int gnss_min_status = 0;
};
/// Keys of section dataset.
std::vector<Field<DatasetConfig>> DatasetFields();

}  // namespace furrow::datasets

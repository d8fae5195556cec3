// The dataset readers' config keys: YAML key, member, unit, valid range and one-line doc of
// each field of DatasetConfig (furrow/datasets/config.hpp; its defaults are the struct's own).
#include "furrow/datasets/config.hpp"

namespace furrow::datasets {

std::vector<Field<DatasetConfig>> DatasetFields() {
  using C = DatasetConfig;
  return {
      NumberField("max_pair_dt_s", &C::max_pair_dt_s, "s", Range::AtLeast(0.0),
                  "EuRoC, bags: largest left/right stamp difference to pair two images"),
      NumberField("rectify_alpha", &C::rectify_alpha, "-", Range::Closed(0.0, 1.0),
                  "EuRoC: stereoRectify free scaling (0 crops to valid pixels, 1 keeps all)"),
      NumberField("gt_max_dt_s", &C::gt_max_dt_s, "s", Range::AtLeast(0.0),
                  "ground truth: largest gap to interpolate a pose at a frame stamp"),
      NumberField("bag_gt_max_dt_s", &C::bag_gt_max_dt_s, "s", Range::AtLeast(0.0),
                  "bags: the same for ground truth from a topic (GNSS gives 1-10 Hz)"),
      NumberField("oxts_max_dt_s", &C::oxts_max_dt_s, "s", Range::AtLeast(0.0),
                  "KITTI raw: the same for ground truth from OXTS (10 Hz synced, 100 Hz raw)"),
      NumberField("gnss_min_status", &C::gnss_min_status, "-", Range::Closed(-1.0, 2.0),
                  "bags: NavSatFix fixes with a lower status are left out (-1 no fix, 0 fix, 1 "
                  "SBAS, 2 GBAS)"),
  };
}

}  // namespace furrow::datasets

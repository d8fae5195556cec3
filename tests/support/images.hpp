// Image helpers shared by the tests.
#pragma once

#include <algorithm>
#include <opencv2/core.hpp>

namespace furrow::testing {

/// The two images have the same size, type and bytes (continuous images).
inline bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::equal(a.datastart, a.dataend, b.datastart);
}

}  // namespace furrow::testing

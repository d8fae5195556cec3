// What a vocabulary holds (words per depth, weights) and how a set of images uses it (words hit,
// features in stopped words, scores between neighbouring and distant images, words shared: the
// cost driver of a database query). For `furrow vocab info` and for choosing a vocabulary.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "furrow/vocab/vocabulary.hpp"

namespace furrow::vocab {

struct VocabularySummary {
  std::map<int, std::size_t> words_by_depth;  ///< depth -> number of words (leaves)
  double weight_min = 0.0, weight_median = 0.0, weight_max = 0.0;  ///< furrow::Summarise's
  std::size_t stopped_words = 0;  ///< words of weight 0 (ignored by Transform)
};

VocabularySummary Summarize(const Vocabulary& voc);

/// Statistics over images in order (a log); "far" pairs image i with image i + n/2 (mod n).
struct WordUsage {
  std::size_t images = 0;
  std::size_t features = 0;
  std::size_t words_used = 0;     ///< words hit by at least one feature
  double words_per_image = 0.0;   ///< mean distinct (non-stopped) words per image
  double stopped_fraction = 0.0;  ///< features in stopped words, 0..1
  double top10_fraction = 0.0;    ///< features in the 10 most used words, 0..1
  double score_next = 0.0;        ///< mean score of consecutive images
  double score_far = 0.0;         ///< mean score of images half the set apart
  double shared_words_far = 0.0;  ///< mean words shared by images half the set apart
};

WordUsage ComputeWordUsage(const Vocabulary& voc, const std::vector<Descriptors>& images);

}  // namespace furrow::vocab

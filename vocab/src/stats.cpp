#include "furrow/vocab/stats.hpp"

#include <algorithm>

#include "furrow/core/statistics.hpp"

namespace furrow::vocab {
namespace {

std::size_t SharedWords(const BowVector& a, const BowVector& b) {
  std::size_t n = 0;
  auto i = a.begin(), j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (i->word == j->word) {
      ++n;
      ++i;
      ++j;
    } else if (i->word < j->word) {
      ++i;
    } else {
      ++j;
    }
  }
  return n;
}

/// Scores and shared words of consecutive and distant pairs.
void PairStatistics(const Vocabulary& voc, const std::vector<BowVector>& bows, WordUsage* u) {
  if (bows.size() < 2) return;
  const std::size_t pairs = bows.size() - 1;
  for (std::size_t i = 0; i < pairs; ++i) {
    const BowVector& far = bows[(i + bows.size() / 2) % bows.size()];
    u->score_next += voc.Score(bows[i], bows[i + 1]);
    u->score_far += voc.Score(bows[i], far);
    u->shared_words_far += static_cast<double>(SharedWords(bows[i], far));
  }
  u->score_next /= static_cast<double>(pairs);
  u->score_far /= static_cast<double>(pairs);
  u->shared_words_far /= static_cast<double>(pairs);
}

}  // namespace

VocabularySummary Summarize(const Vocabulary& voc) {
  VocabularySummary s;
  std::vector<double> weights;
  for (WordId w = 0; w < voc.WordCount(); ++w) {
    ++s.words_by_depth[voc.Depth(voc.WordNode(w))];
    weights.push_back(voc.WordWeight(w));
    s.stopped_words += voc.WordWeight(w) == 0.0 ? 1 : 0;
  }
  const SampleStats w = Summarise(weights);
  s.weight_min = w.min;
  s.weight_median = w.median;
  s.weight_max = w.max;
  return s;
}

WordUsage ComputeWordUsage(const Vocabulary& voc, const std::vector<Descriptors>& images) {
  WordUsage u;
  u.images = images.size();
  std::vector<std::size_t> per_word(voc.WordCount(), 0);
  std::vector<BowVector> bows;
  std::size_t stopped = 0, distinct = 0;
  for (const Descriptors& d : images) {
    for (const WordId w : voc.Quantize(d)) {
      ++per_word[w];
      stopped += voc.WordWeight(w) == 0.0 ? 1 : 0;
    }
    u.features += d.size();
    bows.push_back(voc.Transform(d));
    distinct += bows.back().size();
  }
  u.words_used =
      voc.WordCount() - static_cast<std::size_t>(std::count(per_word.begin(), per_word.end(), 0));
  std::sort(per_word.rbegin(), per_word.rend());
  std::size_t top = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(10, per_word.size()); ++i)
    top += per_word[i];
  if (u.images > 0)
    u.words_per_image = static_cast<double>(distinct) / static_cast<double>(u.images);
  if (u.features > 0) {
    u.stopped_fraction = static_cast<double>(stopped) / static_cast<double>(u.features);
    u.top10_fraction = static_cast<double>(top) / static_cast<double>(u.features);
  }
  PairStatistics(voc, bows, &u);
  return u;
}

}  // namespace furrow::vocab

// Vocabulary training (ALGORITHM.md 3.2): hierarchical k-means++ on binary descriptors with
// bitwise-majority centres, as DBoW2's HKmeansStep, then word weights from the training images.
// Deterministic: the same images, options and generator state give the same tree whatever the
// thread count (each node draws from its own generator, seeded from one draw of `rng`).
#pragma once

#include <cstddef>
#include <functional>
#include <random>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/vocab/vocabulary.hpp"

namespace furrow::vocab {

/// How k-means++ draws the next seed: with probability proportional to D(x)^2, the distance to
/// the closest seed so far (k-means++ as published), or to D(x) as DBoW2's code does.
enum class Seeding { kKMeansPlusPlus, kDbow2 };
/// Names on the command line (`furrow vocab train --seeding`).
inline constexpr EnumName<Seeding> kSeedingNames[] = {{Seeding::kKMeansPlusPlus, "kmeans++"},
                                                      {Seeding::kDbow2, "dbow2"}};

struct TrainingOptions {
  int k = 10;                                  ///< branching factor (children per node), 2..20
  int L = 5;                                   ///< depth (levels below the root), 1..10
  Weighting weighting = Weighting::kTfIdf;     ///< word weights (idf from the training images)
  Scoring scoring = Scoring::kL1;              ///< scoring the vocabulary is used with
  Seeding seeding = Seeding::kKMeansPlusPlus;  ///< D(x)^2 seeding; kDbow2 for DBoW2's D(x)
  int threads = 0;                             ///< worker threads; 0 = hardware concurrency
  /// Safeguard on k-means iterations per node (DBoW2 iterates until the assignment is stable,
  /// with no cap; that is what happens unless this is reached).
  int max_iterations = 200;
};

/// Called after each tree level with (levels done, L), and with (L, L) when weights are set.
using TrainingProgress = std::function<void(int levels_done, int levels_total)>;

/// Trains a vocabulary on the descriptors of a set of images (one Descriptors per image; N_docs
/// for idf = images.size()). Throws std::invalid_argument on options out of range or no
/// descriptors at all.
Vocabulary Train(const std::vector<Descriptors>& images, const TrainingOptions& options,
                 std::mt19937_64& rng, const TrainingProgress& progress = {});

/// Word weights for a tree (3.2): idf = ln(N_docs / N_i) for TF-IDF/IDF (0 when N_i = 0), 1 for
/// TF/binary. Returns the per-node weight table (inner nodes 0). threads: as in TrainingOptions.
LargeVector<double> ComputeWeights(const Vocabulary& tree, const std::vector<Descriptors>& images,
                                   Weighting weighting, int threads = 0);

}  // namespace furrow::vocab

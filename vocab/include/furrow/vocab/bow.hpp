// Bag-of-words vectors and their scores, exactly as DBoW2 defines them (ALGORITHM.md 3.1, 3.4).
// A BowVector is sparse and sorted by word id; a FeatureVector (the direct index) groups feature
// indices by the tree node they passed at a chosen level.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "furrow/core/enum_names.hpp"

namespace furrow::vocab {

using WordId = std::uint32_t;   ///< index of a leaf, in node-id order
using NodeId = std::uint32_t;   ///< index of a tree node, root = 0
using EntryId = std::uint32_t;  ///< index of an image in a Database, in order of Add

/// DBoW2's WeightingType, same numeric values (used in files).
enum class Weighting { kTfIdf = 0, kTf = 1, kIdf = 2, kBinary = 3 };
/// DBoW2's ScoringType, same numeric values (used in files).
enum class Scoring { kL1 = 0, kL2 = 1, kChiSquare = 2, kKl = 3, kBhattacharyya = 4, kDot = 5 };

struct BowEntry {
  WordId word = 0;
  double weight = 0.0;
  bool operator==(const BowEntry& o) const { return word == o.word && weight == o.weight; }
};
/// Sparse vector, sorted by word id, one entry per word, weights > 0.
using BowVector = std::vector<BowEntry>;

struct NodeFeatures {
  NodeId node = 0;
  std::vector<std::uint32_t> features;  ///< indices into the transformed descriptor set, ascending
  bool operator==(const NodeFeatures& o) const { return node == o.node && features == o.features; }
};
/// Direct index of one image: sorted by node id.
using FeatureVector = std::vector<NodeFeatures>;

/// Score of two vectors already normalised as Transform leaves them. L1, L2, chi-square: [0, 1],
/// 1 = identical; Bhattacharyya and dot product: higher is better; KL: lower is better.
double Score(const BowVector& v, const BowVector& w, Scoring scoring);

/// The norm DBoW2 normalises with before scoring: L2 for kL2, none for kDot, else L1.
enum class Norm { kNone, kL1, kL2 };
Norm NormFor(Scoring scoring);
/// Divides v by its L1 or L2 norm (nothing for kNone or a zero vector).
void Normalize(BowVector& v, Norm norm);

/// Names as used on the command line and in `furrow vocab info`.
inline constexpr EnumName<Weighting> kWeightingNames[] = {{Weighting::kTfIdf, "tf-idf"},
                                                          {Weighting::kTf, "tf"},
                                                          {Weighting::kIdf, "idf"},
                                                          {Weighting::kBinary, "binary"}};
inline constexpr EnumName<Scoring> kScoringNames[] = {{Scoring::kL1, "l1"},
                                                      {Scoring::kL2, "l2"},
                                                      {Scoring::kChiSquare, "chi-square"},
                                                      {Scoring::kKl, "kl"},
                                                      {Scoring::kBhattacharyya, "bhattacharyya"},
                                                      {Scoring::kDot, "dot"}};
std::string ToString(Weighting w);  ///< its name in kWeightingNames
std::string ToString(Scoring s);    ///< its name in kScoringNames

}  // namespace furrow::vocab

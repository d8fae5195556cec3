// Scores against hand-computed values (ALGORITHM.md 3.4) and the enum names.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "furrow/vocab/bow.hpp"

namespace furrow::vocab {
namespace {

// v = (0.5, 0.5, 0, 0), w = (0.25, 0, 0.75, 0) over words 1, 2, 3 (L1-normalised).
const BowVector kV = {{1, 0.5}, {2, 0.5}};
const BowVector kW = {{1, 0.25}, {3, 0.75}};

TEST(Score, L1IsOneMinusHalfTheL1Distance) {
  // ||v - w||_1 = 0.25 + 0.5 + 0.75 = 1.5, so s = 1 - 0.75 = 0.25.
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kL1), 0.25);
  EXPECT_DOUBLE_EQ(Score(kV, kV, Scoring::kL1), 1.0);
  EXPECT_DOUBLE_EQ(Score(kV, BowVector{{7, 1.0}}, Scoring::kL1), 0.0);
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kL1), Score(kW, kV, Scoring::kL1));
}

TEST(Score, OthersAsDbow2DefinesThem) {
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kL2), 1.0 - std::sqrt(1.0 - 0.125));
  EXPECT_DOUBLE_EQ(Score(kV, kV, Scoring::kL2), 1.0 - std::sqrt(1.0 - 0.5));
  EXPECT_DOUBLE_EQ(Score(BowVector{{1, 1.0}}, BowVector{{1, 1.0}}, Scoring::kL2), 1.0);
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kChiSquare), 2.0 * (0.5 * 0.25 / 0.75));
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kBhattacharyya), std::sqrt(0.125));
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kDot), 0.125);
  // KL: 0.5 ln(0.5 / 0.25) for word 1, 0.5 (ln 0.5 - ln eps) for word 2 missing from w.
  const double kl = 0.5 * std::log(2.0) + 0.5 * (std::log(0.5) - std::log(DBL_EPSILON));
  EXPECT_DOUBLE_EQ(Score(kV, kW, Scoring::kKl), kl);
  EXPECT_DOUBLE_EQ(Score(kV, kV, Scoring::kKl), 0.0);
}

TEST(Normalize, L1AndL2) {
  BowVector v = {{0, 3.0}, {5, 1.0}};
  Normalize(v, Norm::kL1);
  EXPECT_DOUBLE_EQ(v[0].weight, 0.75);
  EXPECT_DOUBLE_EQ(v[1].weight, 0.25);
  BowVector u = {{0, 3.0}, {5, 4.0}};
  Normalize(u, Norm::kL2);
  EXPECT_DOUBLE_EQ(u[0].weight, 0.6);
  EXPECT_DOUBLE_EQ(u[1].weight, 0.8);
  BowVector empty;
  Normalize(empty, Norm::kL1);
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(NormFor(Scoring::kL2), Norm::kL2);
  EXPECT_EQ(NormFor(Scoring::kDot), Norm::kNone);
  EXPECT_EQ(NormFor(Scoring::kBhattacharyya), Norm::kL1);
}

TEST(Names, RoundTrip) {
  for (int i = 0; i < 4; ++i) {
    const auto w = EnumFromName(kWeightingNames, ToString(static_cast<Weighting>(i)));
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(static_cast<int>(*w), i);
  }
  for (int i = 0; i < 6; ++i) {
    const auto s = EnumFromName(kScoringNames, ToString(static_cast<Scoring>(i)));
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(static_cast<int>(*s), i);
  }
  EXPECT_FALSE(EnumFromName(kScoringNames, "l3").has_value());
  EXPECT_EQ(ToString(Weighting::kTfIdf), "tf-idf");
  EXPECT_EQ(ToString(Scoring::kChiSquare), "chi-square");
}

}  // namespace
}  // namespace furrow::vocab

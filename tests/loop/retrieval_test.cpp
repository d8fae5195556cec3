// Retrieval stages on hand-made candidates: the query window, normalisation, islands and the
// temporal chain (with DLoopDetector's "strictly more than k" rule).
#include <gtest/gtest.h>

#include "furrow/loop/retrieval.hpp"

namespace furrow::loop {
namespace {

Candidate C(vocab::EntryId entry, double t_s, double score) {
  return {entry, static_cast<std::int64_t>(entry) + 100, t_s, score, 0.0};
}

TEST(Normalise, FlagsATinyPreviousScore) {
  const RetrievalConfig config;
  const NormaliseOutcome out = Normalise({C(0, 0.0, 0.5)}, 0.004, config);
  EXPECT_TRUE(out.low_ns);
  EXPECT_TRUE(out.kept.empty());
  EXPECT_FALSE(Normalise({C(0, 0.0, 0.5)}, 0.005, config).low_ns);
}

TEST(Normalise, KeepsScoresAtLeastAlphaTimesNs) {
  const RetrievalConfig config;  // alpha 0.3
  const NormaliseOutcome out =
      Normalise({C(0, 0.0, 0.2), C(1, 1.0, 0.06), C(2, 2.0, 0.0599)}, 0.2, config);
  ASSERT_FALSE(out.low_ns);
  EXPECT_DOUBLE_EQ(out.normaliser, 0.2);
  ASSERT_EQ(out.kept.size(), 2u);
  EXPECT_DOUBLE_EQ(out.kept[0].normalised, 1.0);
  EXPECT_NEAR(out.kept[1].normalised, 0.3, 1e-12);
}

TEST(Normalise, FloorRaisesTheThresholdAfterATinyNs) {
  RetrievalConfig config;
  config.ns_floor = 0.05;
  const NormaliseOutcome out = Normalise({C(0, 0.0, 0.014), C(1, 1.0, 0.016)}, 0.01, config);
  EXPECT_DOUBLE_EQ(out.normaliser, 0.05);
  ASSERT_EQ(out.kept.size(), 1u);  // 0.3 * 0.05 = 0.015
  EXPECT_EQ(out.kept[0].entry, 1u);
  config.ns_floor = 0.0;  // DLD: threshold 0.003, both kept
  EXPECT_EQ(Normalise({C(0, 0.0, 0.014), C(1, 1.0, 0.016)}, 0.01, config).kept.size(), 2u);
}

TEST(GroupIslands, SplitsAtTimeGapsAndSumsScores) {
  const RetrievalConfig config;  // gap < 3 s, span >= 1 s
  // Stamps 0, 1, 2.5 (one island: gaps 1, 1.5), 5.5 (gap 3.0: new), 6.5, 7.2, and 20 alone.
  const std::vector<Candidate> c = {C(5, 7.2, 0.1), C(0, 0.0, 0.1),  C(1, 1.0, 0.3), C(2, 2.5, 0.2),
                                    C(3, 5.5, 0.2), C(4, 6.5, 0.25), C(6, 20.0, 0.9)};
  const std::vector<Island> islands = GroupIslands(c, config, Mode::kImproved);
  ASSERT_EQ(islands.size(), 2u);  // the single result at 20 s spans 0 s: dropped
  EXPECT_EQ(islands[0].first_entry, 0u);
  EXPECT_EQ(islands[0].last_entry, 2u);
  EXPECT_EQ(islands[0].first_id, 100);
  EXPECT_NEAR(islands[0].score, 0.6, 1e-12);
  EXPECT_EQ(islands[0].best.entry, 1u);
  EXPECT_EQ(islands[0].members.front().entry, 1u);  // by descending score
  EXPECT_EQ(islands[1].first_entry, 3u);
  EXPECT_DOUBLE_EQ(islands[1].t_last, 7.2);
  EXPECT_NEAR(islands[1].score, 0.55, 1e-12);
  EXPECT_EQ(BestIsland(islands), 0);
}

TEST(GroupIslands, SpanRuleIsInSecondsAndInclusive) {
  const RetrievalConfig config;
  EXPECT_EQ(GroupIslands({C(0, 10.0, 0.1), C(1, 11.0, 0.1)}, config, Mode::kImproved).size(), 1u);
  EXPECT_EQ(GroupIslands({C(0, 10.0, 0.1), C(1, 10.9, 0.1)}, config, Mode::kImproved).size(), 0u);
}

TEST(GroupIslands, FaithfulModeCountsEntriesAndKeepsASingleResult) {
  const RetrievalConfig config;  // frames: gap < 30, span >= 10
  EXPECT_EQ(GroupIslands({C(7, 0.0, 0.1)}, config, Mode::kFaithful).size(), 1u);
  EXPECT_EQ(GroupIslands({C(7, 0.0, 0.1)}, config, Mode::kImproved).size(), 0u);
  // 0, 9 span 10: kept; 38 (gap 29) joins; 68 (gap 30) starts a new one of span 1: dropped.
  const std::vector<Island> islands = GroupIslands(
      {C(0, 0.0, 0.1), C(9, 0.0, 0.1), C(38, 0.0, 0.1), C(68, 0.0, 0.5)}, config, Mode::kFaithful);
  ASSERT_EQ(islands.size(), 1u);
  EXPECT_EQ(islands[0].last_entry, 38u);
  EXPECT_EQ(BestIsland({}), -1);
}

Island Span(double t_first, double t_last) {
  Island i;
  i.t_first = t_first;
  i.t_last = t_last;
  i.first_entry = static_cast<vocab::EntryId>(t_first);
  i.last_entry = static_cast<vocab::EntryId>(t_last);
  return i;
}

TEST(TemporalWindow, PassesOnlyWhenTheChainIsStrictlyLongerThanK) {
  const RetrievalConfig config;  // k = 5
  TemporalWindow window;
  for (int q = 0; q < 7; ++q) {
    const int chain = window.Update(Span(10.0 + q, 12.0 + q), static_cast<vocab::EntryId>(100 + q),
                                    100.0 + 0.5 * q, config, Mode::kImproved);
    EXPECT_EQ(chain, q + 1);
    EXPECT_EQ(TemporalWindow::Passes(chain, config.k), q + 1 >= 6) << "chain " << chain;
  }
}

TEST(TemporalWindow, RestartsOnAFarIslandOrALateQuery) {
  const RetrievalConfig config;  // island gap <= 3 s, query gap <= 2 s
  TemporalWindow window;
  EXPECT_EQ(window.Update(Span(10, 12), 0, 100.0, config, Mode::kImproved), 1);
  EXPECT_EQ(window.Update(Span(15, 16), 1, 101.0, config, Mode::kImproved), 2);    // gap 3: fits
  EXPECT_EQ(window.Update(Span(19.5, 20), 2, 102.0, config, Mode::kImproved), 1);  // gap 3.5
  EXPECT_EQ(window.Update(Span(19, 21), 3, 104.0, config, Mode::kImproved), 2);    // query gap 2
  EXPECT_EQ(window.Update(Span(19, 21), 4, 106.5, config, Mode::kImproved), 1);    // 2.5 s late
  EXPECT_EQ(window.chain(), 1);
}

TEST(TemporalWindow, FaithfulModeCountsEntries) {
  const RetrievalConfig config;  // group gap <= 30, query gap <= 20 entries
  TemporalWindow window;
  EXPECT_EQ(window.Update(Span(100, 110), 500, 0.0, config, Mode::kFaithful), 1);
  EXPECT_EQ(window.Update(Span(140, 150), 520, 0.0, config, Mode::kFaithful), 2);
  EXPECT_EQ(window.Update(Span(140, 150), 541, 0.0, config, Mode::kFaithful), 1);
}

}  // namespace
}  // namespace furrow::loop

// Tests for furrow::Stopwatch and furrow::StageTimer: elapsed time, stage order, statistics,
// the text table and the RAII scope.
#include "furrow/core/stopwatch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace furrow {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

TEST(Stopwatch, MeasuresAtLeastTheElapsedTimeAndRestarts) {
  Stopwatch watch;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double ms = watch.ElapsedMs();
  EXPECT_GE(ms, 20.0);
  EXPECT_LT(ms, 10000.0);
  EXPECT_NEAR(watch.ElapsedS(), watch.ElapsedMs() / 1000.0, 1e-3);
  watch.Restart();
  EXPECT_LT(watch.ElapsedMs(), ms);
}

TEST(StageTimer, EmptyTimerHasNoStatsAndAHeaderOnly) {
  const StageTimer timer;
  EXPECT_TRUE(timer.Stats().empty());
  EXPECT_EQ(Lines(timer.Table()).size(), 1u);
}

TEST(StageTimer, StatsInFirstSeenOrder) {
  StageTimer timer;
  timer.Add("track", 1.0);
  timer.Add("extract", 2.0);
  timer.Add("track", 3.0);
  timer.Add("backend", 4.0);
  timer.Add("extract", 5.0);
  const std::vector<StageStats> stats = timer.Stats();
  ASSERT_EQ(stats.size(), 3u);
  EXPECT_EQ(stats[0].stage, "track");
  EXPECT_EQ(stats[1].stage, "extract");
  EXPECT_EQ(stats[2].stage, "backend");
  EXPECT_EQ(stats[0].ms.count, 2u);
  EXPECT_EQ(stats[1].ms.count, 2u);
  EXPECT_EQ(stats[2].ms.count, 1u);
}

TEST(StageTimer, MeanMedianP95Total) {
  StageTimer timer;
  for (int i = 20; i >= 1; --i)
    timer.Add("loop", static_cast<double>(i));  // 1..20 ms
  timer.Add("one", 42.0);
  const std::vector<StageStats> stats = timer.Stats();
  ASSERT_EQ(stats.size(), 2u);
  const StageStats& s = stats[0];
  EXPECT_EQ(s.stage, "loop");
  EXPECT_EQ(s.ms.count, 20u);
  EXPECT_DOUBLE_EQ(s.ms.total, 210.0);
  EXPECT_DOUBLE_EQ(s.ms.mean, 10.5);
  EXPECT_DOUBLE_EQ(s.ms.median, 10.5);
  EXPECT_NEAR(s.ms.p95, 19.05, 1e-12);  // rank 0.95 * 19 = 18.05
  const StageStats& one = stats[1];
  EXPECT_EQ(one.ms.count, 1u);
  EXPECT_DOUBLE_EQ(one.ms.mean, 42.0);
  EXPECT_DOUBLE_EQ(one.ms.median, 42.0);
  EXPECT_DOUBLE_EQ(one.ms.p95, 42.0);
  EXPECT_DOUBLE_EQ(one.ms.total, 42.0);
}

TEST(StageTimer, SkewedSamplesSeparateMedianFromMean) {
  StageTimer timer;
  for (double ms : {1.0, 1.0, 1.0, 1.0, 96.0})
    timer.Add("io", ms);
  const StageStats s = timer.Stats().at(0);
  EXPECT_DOUBLE_EQ(s.ms.median, 1.0);
  EXPECT_DOUBLE_EQ(s.ms.mean, 20.0);
  EXPECT_NEAR(s.ms.p95, 77.0, 1e-12);  // rank 3.8: 1 + 0.8 * 95
}

TEST(StageTimer, TableHasHeaderAndOneLinePerStage) {
  StageTimer timer;
  timer.Add("frontend.extract", 12.5);
  timer.Add("frontend.track", 3.25);
  timer.Add("loop.query", 0.5);
  const std::vector<std::string> lines = Lines(timer.Table());
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find("median"), std::string::npos);
  EXPECT_NE(lines[0].find("p95"), std::string::npos);
  EXPECT_EQ(lines[1].rfind("frontend.extract", 0), 0u);
  EXPECT_EQ(lines[2].rfind("frontend.track", 0), 0u);
  EXPECT_EQ(lines[3].rfind("loop.query", 0), 0u);
  EXPECT_NE(lines[1].find("12.500"), std::string::npos) << lines[1];
  // Fixed width: every row is as long as the header.
  for (const std::string& line : lines)
    EXPECT_EQ(line.size(), lines[0].size()) << line;
}

TEST(StageTimer, TableKeepsOneLinePerStageForLongNames) {
  StageTimer timer;
  const std::string long_name(300, 'x');
  timer.Add(long_name, 1.0);
  timer.Add("after", 2.0);
  const std::vector<std::string> lines = Lines(timer.Table());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1].rfind(long_name, 0), 0u);
  EXPECT_NE(lines[1].find("1.000"), std::string::npos);
  EXPECT_EQ(lines[2].rfind("after", 0), 0u);
}

TEST(StageTimerScope, AddsOneSampleOfAtLeastTheElapsedTime) {
  StageTimer timer;
  {
    StageTimer::Scope scope(timer, "sleep");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::vector<StageStats> stats = timer.Stats();
  ASSERT_EQ(stats.size(), 1u);
  EXPECT_EQ(stats[0].stage, "sleep");
  EXPECT_EQ(stats[0].ms.count, 1u);
  EXPECT_GE(stats[0].ms.total, 20.0);
  EXPECT_LT(stats[0].ms.total, 10000.0);
}

TEST(StageTimerScope, RecordsWhenAnExceptionUnwinds) {
  StageTimer timer;
  try {
    StageTimer::Scope scope(timer, "failing");
    throw std::runtime_error("boom");
  } catch (const std::runtime_error&) {
  }
  ASSERT_EQ(timer.Stats().size(), 1u);
  EXPECT_EQ(timer.Stats()[0].ms.count, 1u);
  EXPECT_GE(timer.Stats()[0].ms.total, 0.0);
}

}  // namespace
}  // namespace furrow

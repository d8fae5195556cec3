// Unit tests of what `furrow run` writes (furrow/report/run_report.hpp), part 2: run.yaml,
// report.html, the final graph and the timing table, on the runs of run_fixture.hpp.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "furrow/report/svg.hpp"
#include "run_fixture.hpp"

namespace furrow::report {
namespace {

using testing::Count;
using testing::kConfigYaml;
using testing::kInput;
using testing::RunReport;
using testing::SimRun;
using testing::XmlProblem;

TEST_F(RunReport, RunYamlHasTheConfigVerbatimAndTheCommand) {
  const std::string off = RunYaml(Off().info), on = RunYaml(On().info);
  for (const std::string& yaml : {off, on}) {
    ASSERT_GE(yaml.size(), kConfigYaml.size());
    EXPECT_EQ(yaml.substr(yaml.size() - kConfigYaml.size()), kConfigYaml);
    EXPECT_NE(yaml.find("\n# command: " + Off().info.command_line + "\n"), std::string::npos);
    EXPECT_NE(yaml.find("# input: " + kInput), std::string::npos);
    // Everything before the config is comments.
    std::size_t at = 0;
    for (std::size_t end; (end = yaml.find('\n', at)) < yaml.size() - kConfigYaml.size();
         at = end + 1)
      EXPECT_EQ(yaml[at], '#') << yaml.substr(at, end - at);
  }
  EXPECT_NE(off.find("# vocabulary: none (loops off)"), std::string::npos);
  EXPECT_NE(
      on.find(std::string("# vocabulary: ") + FURROW_DEFAULT_VOCAB + ", checksum 0123456789abcdef"),
      std::string::npos);
  EXPECT_NE(on.find(std::string("--vocab ") + FURROW_DEFAULT_VOCAB), std::string::npos);
}

TEST_F(RunReport, ReportHtmlIsOneSelfContainedPage) {
  const RunInfo& info = On().info;
  for (const SimRun* run : {&Off(), &On()}) {
    const std::string html = ReportHtml(*run->pipeline, run->info);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
    EXPECT_EQ(Count(html, "<html"), 1u);
    EXPECT_EQ(Count(html, "</body>"), 1u);
    // The trajectories, the error over time, the loops' errors, the status histogram: inline.
    EXPECT_EQ(Count(html, "<svg"), 4u);
    EXPECT_EQ(Count(html, "</svg>"), 4u);
    EXPECT_EQ(html.find("<?xml"), std::string::npos);
    for (std::size_t at = html.find("<svg"); at != std::string::npos;
         at = html.find("<svg", at + 1)) {
      const std::size_t end = html.find("</svg>", at) + 6;
      EXPECT_EQ(XmlProblem(html.substr(at, end - at)), "") << "SVG at offset " << at;
    }
    EXPECT_GE(Count(html, "<polyline"), 5u);  // three trajectories, two error curves
    // No network: the only URL is the SVG namespace.
    for (const char* scheme : {"http://", "https://"}) {
      for (std::size_t at = html.find(scheme); at != std::string::npos;
           at = html.find(scheme, at + 1))
        EXPECT_EQ(html.compare(at, 26, "http://www.w3.org/2000/svg"), 0) << html.substr(at, 60);
    }
    EXPECT_EQ(html.find(" src="), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    // Every string the user controls is escaped.
    for (const std::string& hostile :
         {info.input, info.kind, info.warnings[0], info.command_line, kConfigYaml}) {
      EXPECT_EQ(html.find(hostile), std::string::npos) << hostile;
      EXPECT_NE(html.find(XmlEscape(hostile)), std::string::npos) << hostile;
    }
    EXPECT_EQ(html.find("<b>"), std::string::npos);
    EXPECT_EQ(html.find("<unreadable>"), std::string::npos);
    EXPECT_EQ(html.find("<not a tag>"), std::string::npos);
    // One ledger row per loop with a pose, one per failed candidate in the details.
    EXPECT_EQ(Count(html, "<tr class=\"accepted\">"),
              static_cast<std::size_t>(AcceptedLoops(*run->pipeline)));
    std::size_t failed = 0;
    for (const slam::LoopCandidate& c : run->pipeline->loops())
      failed += c.decision == slam::LoopDecision::kRejectedGeometry;
    EXPECT_NE(html.find("<details><summary>" + std::to_string(failed) + " candidates failed"),
              std::string::npos);
    EXPECT_EQ(Count(html, "<tr class=\"rejected_geometry\">"), failed);
    EXPECT_EQ(Count(html, "data-report-ready"), 1u);
  }
  // Without ground truth: one map and the status histogram, and it says so.
  const std::string plain = ReportHtml(*Off().pipeline, WithoutTruth(Off()));
  EXPECT_EQ(Count(plain, "<svg"), 2u);
  EXPECT_NE(plain.find("No ground truth"), std::string::npos);
}

TEST_F(RunReport, ReportHtmlWithGroundTruthMatchingNoPoseIsAnEmptyErrorPanel) {
  // Ground truth that covers no frame: both evaluations are invalid and have no error samples.
  // The error-over-time panel used to step its time axis from 1e300 forever.
  RunInfo info = Off().info;
  info.evaluation = slam::RunEvaluation{};
  const std::string html = ReportHtml(*Off().pipeline, info);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
  for (std::size_t at = html.find("<svg"); at != std::string::npos;
       at = html.find("<svg", at + 1)) {
    const std::size_t end = html.find("</svg>", at) + 6;
    EXPECT_EQ(XmlProblem(html.substr(at, end - at)), "") << "SVG at offset " << at;
  }
}

TEST_F(RunReport, FinalGraphHasEveryKeyframeAndTheKeptEdges) {
  for (const SimRun* run : {&Off(), &On()}) {
    const slam::Pipeline& p = *run->pipeline;
    const PoseGraph graph = FinalGraph(p);
    ASSERT_EQ(graph.nodes.size(), p.keyframes().size());
    const std::map<std::int64_t, Pose> corrected = p.KeyframePoses();
    for (const slam::KeyframeNode& k : p.keyframes()) {
      ASSERT_EQ(graph.nodes.count(k.id), 1u);
      EXPECT_EQ(graph.nodes.at(k.id).T_w_k.translation(), corrected.at(k.id).translation());
    }
    std::set<std::int64_t> accepted;
    for (const slam::LoopCandidate& c : p.loops())
      if (c.decision == slam::LoopDecision::kAccepted) accepted.insert(c.edge_id);
    std::size_t odometry = 0;
    for (const PoseGraphEdge& e : graph.edges) {
      if (e.kind == EdgeKind::kOdometry) {
        ++odometry;
        EXPECT_EQ(e.b, e.a + 1);
      } else {
        EXPECT_EQ(e.kind, EdgeKind::kLoop);
        EXPECT_EQ(accepted.count(e.id), 1u) << "edge " << e.id << " is not an accepted loop";
      }
    }
    EXPECT_EQ(odometry, p.keyframes().size() - 1);  // one tracking segment
    EXPECT_EQ(graph.edges.size(), odometry + accepted.size());
  }
}

TEST_F(RunReport, TimingTableListsThePipelineStages) {
  for (const SimRun* run : {&Off(), &On()}) {
    const std::string table = TimingTable(*run->pipeline, run->info);
    const auto stages = run->pipeline->timer().Stats();
    ASSERT_GE(stages.size(), 4u);
    for (const StageStats& s : stages)
      EXPECT_NE(table.find(s.stage), std::string::npos) << s.stage;
    for (const char* stage : {"frame", "frontend", "tracking"})
      EXPECT_NE(table.find(stage), std::string::npos) << stage;
    EXPECT_NE(table.find("wall 1.5 s for 2.9 s of data: real-time factor 1.93; peak memory 123 MB"),
              std::string::npos)
        << table;
  }
  EXPECT_NE(TimingTable(*On().pipeline, On().info).find("loop_detection"), std::string::npos);
}

}  // namespace
}  // namespace furrow::report

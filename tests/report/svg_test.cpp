// Unit tests of the SVG writer (furrow/report/svg.hpp): escaping, the document SvgWriter
// assembles, and the trajectory plot of `furrow eval --plot`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "checks.hpp"
#include "furrow/report/svg.hpp"

namespace furrow::report {
namespace {

using testing::Count;
using testing::XmlProblem;

TEST(XmlEscape, EscapesTheMarkupCharacters) {
  EXPECT_EQ(XmlEscape("&"), "&amp;");
  EXPECT_EQ(XmlEscape("<"), "&lt;");
  EXPECT_EQ(XmlEscape(">"), "&gt;");
  EXPECT_EQ(XmlEscape("\""), "&quot;");
  EXPECT_EQ(XmlEscape("a<b>&\"c"), "a&lt;b&gt;&amp;&quot;c");
  EXPECT_EQ(XmlEscape("&amp;"), "&amp;amp;");  // not idempotent: escapes what it is given
  EXPECT_EQ(XmlEscape("plain text, 1.5 m"), "plain text, 1.5 m");
  EXPECT_EQ(XmlEscape(""), "");
  // The header documents &, <, > and ": an apostrophe stays (safe in text and in the writers'
  // double-quoted attributes).
  EXPECT_EQ(XmlEscape("it's"), "it's");
}

TEST(SvgWriter, DocumentWithEveryElementIsWellFormed) {
  SvgWriter svg(320, 200);
  svg.Rect(0, 0, 320, 200, {"none", 1.0, "white", ""});
  svg.Line(10, 10, 100, 10, {"#444", 2.0, "none", "6 4"});
  svg.Polyline({{10, 20}, {50, 60.0}, {90, 20}}, {"#2166ac", 1.5, "none", ""});
  svg.Polyline({}, {"#000", 1.0, "none", ""});  // nothing drawn
  svg.Circle(160, 100, 3, {"none", 1.0, "#d73027", ""});
  svg.Text(20, 180, "x < 5 & y > \"3\"", {12.0, "start", "#222", true, -90.0});
  svg.GradientRect(10, 150, 100, 10, {ColourMap(0.0), ColourMap(0.5), ColourMap(1.0)});
  const std::string doc = svg.Finish();
  EXPECT_EQ(XmlProblem(doc), "") << doc;
  EXPECT_EQ(doc.rfind("<?xml", 0), 0u);
  EXPECT_NE(doc.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(doc.find("width=\"320.0\" height=\"200.0\""), std::string::npos);
  EXPECT_EQ(doc.substr(doc.size() - 7), "</svg>\n");
  EXPECT_EQ(Count(doc, "<polyline"), 1u);
  EXPECT_NE(doc.find("points=\"10.0,20.0 50.0,60.0 90.0,20.0\""), std::string::npos) << doc;
  EXPECT_NE(doc.find("stroke-dasharray=\"6 4\""), std::string::npos);
  EXPECT_NE(doc.find(">x &lt; 5 &amp; y &gt; &quot;3&quot;</text>"), std::string::npos) << doc;
  EXPECT_NE(doc.find("font-weight=\"bold\""), std::string::npos);
  EXPECT_NE(doc.find("rotate(-90.0 20.0 180.0)"), std::string::npos);
  EXPECT_EQ(Count(doc, "<stop "), 3u);
  EXPECT_NE(doc.find("fill=\"url(#gradient0)\""), std::string::npos);
  EXPECT_NE(doc.find("<linearGradient id=\"gradient0\""), std::string::npos);
}

TEST(SvgWriter, GradientsGetDistinctIds) {
  SvgWriter svg(100, 100);
  svg.GradientRect(0, 0, 10, 10, {"#000", "#fff"});
  svg.GradientRect(0, 20, 10, 10, {"#fff", "#000"});
  const std::string doc = svg.Finish();
  EXPECT_EQ(XmlProblem(doc), "");
  EXPECT_EQ(Count(doc, "id=\"gradient0\""), 1u);
  EXPECT_EQ(Count(doc, "id=\"gradient1\""), 1u);
}

TEST(ColourMap, EndsAreViridisAndInputIsClamped) {
  EXPECT_EQ(ColourMap(0.0), "#440154");
  EXPECT_EQ(ColourMap(1.0), "#fde725");
  EXPECT_EQ(ColourMap(-3.0), ColourMap(0.0));
  EXPECT_EQ(ColourMap(7.0), ColourMap(1.0));
  EXPECT_EQ(ColourMap(std::nan("")), ColourMap(0.0));
  EXPECT_EQ(ColourMap(0.5).size(), 7u);
}

TEST(NiceStep, IsOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(NiceStep(1.0), 1.0);
  EXPECT_DOUBLE_EQ(NiceStep(0.23), 0.2);
  EXPECT_DOUBLE_EQ(NiceStep(4.0), 5.0);
  EXPECT_DOUBLE_EQ(NiceStep(80.0), 100.0);
  EXPECT_DOUBLE_EQ(NiceStep(0.0), 1.0);
  EXPECT_DOUBLE_EQ(NiceStep(-2.0), 1.0);
}

TEST(RenderTrajectoryPlot, PanelsPerEstimateAndEscapedLabels) {
  TrajectoryPlot plot;
  plot.title = "ref <a> & \"b\"";
  for (int i = 0; i <= 40; ++i) {
    const double a = 0.05 * i * 3.14159265358979;
    plot.reference_m.emplace_back(10.0 * std::cos(a), 5.0 * std::sin(a));
  }
  for (int e = 0; e < 2; ++e) {
    PlotEstimate estimate;
    estimate.label = "est" + std::to_string(e) + " <ATE>";
    for (std::size_t i = 0; i < plot.reference_m.size(); ++i) {
      estimate.points_m.push_back(plot.reference_m[i] + Eigen::Vector2d(0.1 * e, 0.0));
      estimate.error_m.push_back(0.01 * static_cast<double>(i));
    }
    plot.estimates.push_back(estimate);
  }
  const std::string doc = RenderTrajectoryPlot(plot);
  EXPECT_EQ(XmlProblem(doc), "");
  EXPECT_NE(doc.find("ref &lt;a&gt; &amp; &quot;b&quot;"), std::string::npos);
  EXPECT_NE(doc.find("est0 &lt;ATE&gt;"), std::string::npos);
  EXPECT_NE(doc.find("est1 &lt;ATE&gt;"), std::string::npos);
  EXPECT_EQ(doc.find("<ATE>"), std::string::npos);
  EXPECT_GE(Count(doc, "<polyline"), 4u);  // a reference and an estimate per panel
  EXPECT_NE(doc.find("x [m]"), std::string::npos);
  EXPECT_NE(doc.find("error [m]"), std::string::npos);
  // An empty plot is still one well-formed document.
  EXPECT_EQ(XmlProblem(RenderTrajectoryPlot(TrajectoryPlot{})), "");
}

TEST(BoxPlot, SamplesAndEmptyPanelsAreWellFormed) {
  SvgWriter svg(600, 400);
  BoxPlot(svg, 60, 50, 170, 260, "error", {1.0, 2.0, 3.0, 4.0, 100.0}, "cm");
  BoxPlot(svg, 300, 50, 170, 260, "none", {}, "deg");
  const std::string doc = svg.Finish();
  EXPECT_EQ(XmlProblem(doc), "");
  EXPECT_NE(doc.find("error [cm]"), std::string::npos);
  EXPECT_NE(doc.find("1 above the axis"), std::string::npos);  // 100 > q3 + 3 IQR
  EXPECT_NE(doc.find("n 5, median 3, max 100"), std::string::npos);
  EXPECT_NE(doc.find("no samples"), std::string::npos);
}

TEST(XmlProblem, CatchesWhatTheWritersMustNotProduce) {
  // The checker the other tests rely on must fail on broken documents.
  EXPECT_EQ(XmlProblem("<svg><g/></svg>"), "");
  EXPECT_NE(XmlProblem("<svg><g></svg>"), "");
  EXPECT_NE(XmlProblem("<svg><text>a < b</text></svg>"), "");
  EXPECT_NE(XmlProblem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(XmlProblem("<svg a=b></svg>"), "");
  EXPECT_NE(XmlProblem("<svg></svg><svg></svg>"), "");
  EXPECT_NE(XmlProblem("<svg>"), "");
}

}  // namespace
}  // namespace furrow::report

// The SVG figures of `furrow loops` (loops_report.hpp): the ground-truth path from above with
// each detection a cross at the query camera, coloured by its translation error (red and larger
// when wrong), as the paper's figure; and box plots of the error distributions.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "furrow/core/format.hpp"
#include "furrow/report/loops_report.hpp"
#include "furrow/report/svg.hpp"

namespace furrow::report {
namespace {

constexpr double kMapPx = 640.0, kMargin = 56.0, kBarH = 70.0;

struct MapView {
  Eigen::Vector2d lo, hi;
  double px_per_m = 1.0;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    return {kMargin + (p.x() - lo.x()) * px_per_m, kMargin + (hi.y() - p.y()) * px_per_m};
  }
};

void Cross(SvgWriter& svg, const Eigen::Vector2d& c, double r, const SvgStyle& style) {
  svg.Line(c.x() - r, c.y() - r, c.x() + r, c.y() + r, style);
  svg.Line(c.x() - r, c.y() + r, c.x() + r, c.y() - r, style);
}

void DrawDetections(SvgWriter& svg, const MapView& view, const LoopsRun& run, double max_err) {
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < run.keyframes.size(); ++i)
    index[run.keyframes[i].id] = i;
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    const loop::LoopResult& r = run.results[i];
    if (r.status != loop::LoopStatus::kLoopDetected || !run.checks[i]) continue;
    const eval::DetectionCheck& c = *run.checks[i];
    const Pose& q = *run.keyframes[index.at(r.query_id)].T_w_c_gt;
    const Pose& m = *run.keyframes[index.at(r.match_id)].T_w_c_gt;
    const Eigen::Vector2d pq = view(q.translation().head<2>());
    SvgStyle link;
    link.stroke = c.correct ? "#9ab" : "#d22";
    link.stroke_width = 0.6;
    svg.Line(pq.x(), pq.y(), view(m.translation().head<2>()).x(),
             view(m.translation().head<2>()).y(), link);
    SvgStyle style;
    style.stroke = c.correct ? ColourMap(std::min(1.0, c.translation_error_m / max_err)) : "#d22";
    style.stroke_width = c.correct ? 1.6 : 2.4;
    Cross(svg, pq, c.correct ? 4.0 : 7.0, style);
  }
}

}  // namespace

std::string LoopsMapSvg(const LoopsRun& run) {
  std::vector<Eigen::Vector2d> path;
  for (const std::optional<Pose>& p : run.gt_frames)
    if (p) path.push_back(p->translation().head<2>());
  MapView view;
  view.lo = view.hi = path.empty() ? Eigen::Vector2d::Zero() : path.front();
  for (const Eigen::Vector2d& p : path) {
    view.lo = view.lo.cwiseMin(p);
    view.hi = view.hi.cwiseMax(p);
  }
  const Eigen::Vector2d span = (view.hi - view.lo).cwiseMax(1.0);
  view.px_per_m = kMapPx / std::max(span.x(), span.y());
  const double w = std::max(span.x() * view.px_per_m + 2 * kMargin, 720.0);
  const double h = span.y() * view.px_per_m + 2 * kMargin + kBarH;
  SvgWriter svg(w, h);
  svg.Rect(0, 0, w, h, {"none", 1.0, "white", ""});
  svg.Text(kMargin, 24, "furrow loops: " + run.log + " (" + loop::ToString(run.mode) + ")",
           {14.0, "start", "#222", true, 0.0});
  std::vector<Eigen::Vector2d> px;
  for (const Eigen::Vector2d& p : path)
    px.push_back(view(p));
  svg.Polyline(px, {"#999", 1.2, "none", ""});
  double max_err = 1e-3;
  for (const std::optional<eval::DetectionCheck>& c : run.checks)
    if (c && c->correct) max_err = std::max(max_err, c->translation_error_m);
  DrawDetections(svg, view, run, max_err);
  const double bar_y = h - kBarH + 24;
  std::vector<std::string> colours;
  for (int i = 0; i <= 8; ++i)
    colours.push_back(ColourMap(i / 8.0));
  svg.GradientRect(kMargin, bar_y, 200, 10, colours);
  svg.Text(kMargin, bar_y + 24, "0", {10.0, "start", "#333", false, 0.0});
  svg.Text(kMargin + 200, bar_y + 24, General(max_err, 3) + " m",
           {10.0, "end", "#333", false, 0.0});
  svg.Text(kMargin + 220, bar_y + 9, "cross: query camera of a detection, line to its match;",
           {11.0, "start", "#333", false, 0.0});
  svg.Text(kMargin + 220, bar_y + 24, "colour: translation error of T_m_q; large red: wrong",
           {11.0, "start", "#333", false, 0.0});
  const double bar_m = NiceStep(span.x() / 5.0);
  svg.Line(w - kMargin - bar_m * view.px_per_m, bar_y + 5, w - kMargin, bar_y + 5,
           {"#222", 2.0, "none", ""});
  svg.Text(w - kMargin, bar_y + 24, General(bar_m, 6) + " m", {10.0, "end", "#333", false, 0.0});
  return svg.Finish();
}

std::string LoopsErrorsSvg(const LoopsRun& run) {
  std::vector<double> distance, translation, rotation, gt;
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    if (run.results[i].status != loop::LoopStatus::kLoopDetected || !run.checks[i]) continue;
    const eval::DetectionCheck& c = *run.checks[i];
    gt.push_back(c.gt_distance_m);
    if (!run.results[i].has_pose) continue;
    distance.push_back(100.0 * c.distance_error_m);
    translation.push_back(100.0 * c.translation_error_m);
    rotation.push_back(c.rotation_error_deg);
  }
  constexpr double kW = 170.0, kH = 300.0, kGap = 70.0, kX0 = 60.0, kY0 = 70.0;
  SvgWriter svg(kX0 + 4 * (kW + kGap), kY0 + kH + 50);
  svg.Rect(0, 0, kX0 + 4 * (kW + kGap), kY0 + kH + 50, {"none", 1.0, "white", ""});
  svg.Text(
      kX0, 26,
      "furrow loops: error of each detection (" + run.log + ", " + loop::ToString(run.mode) + ")",
      {14.0, "start", "#222", true, 0.0});
  BoxPlot(svg, kX0, kY0, kW, kH, "distance error", distance, "cm");
  BoxPlot(svg, kX0 + (kW + kGap), kY0, kW, kH, "translation error", translation, "cm");
  BoxPlot(svg, kX0 + 2 * (kW + kGap), kY0, kW, kH, "rotation error", rotation, "deg");
  BoxPlot(svg, kX0 + 3 * (kW + kGap), kY0, kW, kH, "ground-truth distance", gt, "m");
  return svg.Finish();
}

}  // namespace furrow::report

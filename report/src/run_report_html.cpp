// report.html of `furrow run` (run_report.hpp): one self-contained page. Sections: summary and
// metrics side by side; trajectories from above (ground truth, odometry, loop-corrected) with the
// loops as links coloured by verdict; translation error over time; the loop ledger (a table
// sorted by clicking a header); box plots of the loops' errors; the detector's status
// histogram; timings; the effective config. Inline SVG and a small inline script, no network.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "furrow/core/format.hpp"
#include "furrow/eval/alignment.hpp"
#include "furrow/report/loops_report.hpp"
#include "furrow/report/run_report.hpp"
#include "furrow/report/svg.hpp"

namespace furrow::report {
namespace {

constexpr double kPlotW = 760.0, kPlotH = 520.0, kPlotMargin = 56.0;

/// A number on the page: `digits` decimals, a dash when not finite.
std::string Cell(double v, int digits) {
  return std::isfinite(v) ? Fixed(v, digits) : "&ndash;";
}

/// An SVG document for inline use in HTML: without its XML declaration.
std::string Inline(const std::string& svg) {
  if (svg.rfind("<?xml", 0) != 0) return svg;
  return svg.substr(svg.find('\n') + 1);
}

const char* VerdictColour(const std::string& verdict, bool accepted) {
  if (!accepted) return "#9b59b6";
  if (verdict == "helpful") return "#1a9850";
  if (verdict == "harmful") return "#d73027";
  return "#888888";
}

/// Two world axes spanning the reference's largest extents (x-y for the simulator, x-z for
/// KITTI), chosen once for all curves of the page.
struct Plane {
  int a = 0, b = 1;
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const { return {p(a), p(b)}; }
};

Plane ChoosePlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d span = points.empty() ? Eigen::Vector3d(1, 1, 0) : Eigen::Vector3d(hi - lo);
  int smallest = 0;
  for (int i = 1; i < 3; ++i)
    if (span(i) < span(smallest)) smallest = i;
  Plane plane;
  plane.a = smallest == 0 ? 1 : 0;
  plane.b = smallest == 2 ? 1 : 2;
  return plane;
}

struct RunMapView {
  Eigen::Vector2d lo, hi;
  double scale = 1.0;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    return {kPlotMargin + (p.x() - lo.x()) * scale, kPlotMargin + (hi.y() - p.y()) * scale};
  }
};

/// Curves and loops in one world: the reference's when there is ground truth (estimates
/// aligned), else the odometry's.
struct MapData {
  std::vector<Eigen::Vector3d> gt, odometry, corrected;
  struct Link {
    Eigen::Vector3d q, m;
    std::string colour;
    bool dashed = false;
  };
  std::vector<Link> links;
};

std::vector<Eigen::Vector3d> Positions(const Trajectory& t) {
  std::vector<Eigen::Vector3d> out;
  for (const StampedPose& p : t)
    out.push_back(p.pose.translation());
  return out;
}

MapData CollectMap(const slam::Pipeline& pipeline, const RunInfo& info) {
  MapData d;
  std::optional<eval::Alignment> align;
  if (info.evaluation && info.evaluation->loops.valid) {
    d.gt = Positions(info.evaluation->loops.ref_matched);
    d.corrected = Positions(info.evaluation->loops.est_aligned);
    align = info.evaluation->loops.alignment;
    if (info.evaluation->odometry.valid) {
      d.odometry = Positions(info.evaluation->odometry.est_aligned);
    }
  } else {
    d.odometry = Positions(pipeline.OdometryTrajectory());
    d.corrected = Positions(pipeline.Trajectory());
  }
  const std::map<std::int64_t, Pose> kf = pipeline.KeyframePoses();
  const auto where = [&](std::int64_t id) {
    const Pose& p = kf.at(id);
    return align ? eval::ApplyAlignment(*align, p).translation() : p.translation();
  };
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    if (c.decision == slam::LoopDecision::kRejectedGeometry) continue;
    std::string verdict = "unknown";
    if (info.evaluation) {
      for (const slam::LedgerEntry& e : info.evaluation->ledger)
        if (e.loop == i) verdict = e.verdict;
    }
    const bool accepted = c.decision == slam::LoopDecision::kAccepted;
    d.links.push_back({where(c.result.query_id), where(c.result.match_id),
                       VerdictColour(verdict, accepted), !accepted});
  }
  return d;
}

std::string MapSvg(const MapData& d) {
  std::vector<Eigen::Vector3d> all = d.gt;
  all.insert(all.end(), d.odometry.begin(), d.odometry.end());
  all.insert(all.end(), d.corrected.begin(), d.corrected.end());
  const Plane plane = ChoosePlane(d.gt.empty() ? all : d.gt);
  RunMapView view;
  view.lo = Eigen::Vector2d::Constant(1e300);
  view.hi = -view.lo;
  for (const Eigen::Vector3d& p : all) {
    view.lo = view.lo.cwiseMin(plane(p));
    view.hi = view.hi.cwiseMax(plane(p));
  }
  if (all.empty()) view.lo = view.hi = Eigen::Vector2d::Zero();
  const Eigen::Vector2d span = (view.hi - view.lo).cwiseMax(1.0);
  view.scale =
      std::min((kPlotW - 2 * kPlotMargin) / span.x(), (kPlotH - 2 * kPlotMargin) / span.y());
  SvgWriter svg(kPlotW, kPlotH + 40);
  svg.Rect(0, 0, kPlotW, kPlotH + 40, {"none", 1.0, "white", ""});
  const auto curve = [&](const std::vector<Eigen::Vector3d>& pts, const SvgStyle& style) {
    std::vector<Eigen::Vector2d> px;
    for (const Eigen::Vector3d& p : pts)
      px.push_back(view(plane(p)));
    if (px.size() >= 2) svg.Polyline(px, style);
  };
  curve(d.gt, {"#999999", 2.0, "none", "6 4"});
  curve(d.odometry, {"#e08214", 1.4, "none", ""});
  curve(d.corrected, {"#2166ac", 1.4, "none", ""});
  for (const MapData::Link& l : d.links) {
    const Eigen::Vector2d a = view(plane(l.q)), b = view(plane(l.m));
    svg.Line(a.x(), a.y(), b.x(), b.y(), {l.colour, 1.2, "none", l.dashed ? "3 3" : ""});
    svg.Circle(a.x(), a.y(), 2.2, {"none", 1.0, l.colour, ""});
  }
  const char* axes = "xyz";
  const double y = kPlotH + 14;
  svg.Text(kPlotMargin, 20,
           std::string("from above: world ") + axes[plane.a] + " (right) and " + axes[plane.b] +
               " (up), metres",
           {12.0, "start", "#222", true, 0.0});
  const std::array<std::pair<const char*, const char*>, 7> legend = {{
      {"#999999", "ground truth"},
      {"#e08214", "odometry"},
      {"#2166ac", "with loops"},
      {"#1a9850", "loop: helpful"},
      {"#888888", "neutral / unknown"},
      {"#d73027", "harmful"},
      {"#9b59b6", "rejected (dashed)"},
  }};
  double x = kPlotMargin;
  for (const auto& [colour, label] : legend) {
    svg.Line(x, y, x + 18, y, {colour, 3.0, "none", ""});
    svg.Text(x + 22, y + 4, label, {11.0, "start", "#333", false, 0.0});
    x += 30 + 6.2 * static_cast<double>(std::string(label).size());
  }
  const double bar_m = NiceStep(span.x() / 5.0);
  svg.Line(kPlotW - kPlotMargin - bar_m * view.scale, kPlotH - 20, kPlotW - kPlotMargin,
           kPlotH - 20, {"#222", 2.0, "none", ""});
  char label[32];
  std::snprintf(label, sizeof(label), "%g m", bar_m);
  svg.Text(kPlotW - kPlotMargin, kPlotH - 26, label, {11.0, "end", "#222", false, 0.0});
  return svg.Finish();
}

std::string ErrorOverTimeSvg(const slam::RunEvaluation& e) {
  SvgWriter svg(kPlotW, 300);
  svg.Rect(0, 0, kPlotW, 300, {"none", 1.0, "white", ""});
  const double x0 = kPlotMargin, x1 = kPlotW - 20, y0 = 30, y1 = 250;
  double t_lo = 1e300, t_hi = -1e300, e_hi = 1e-3;
  for (const eval::EvalResult* r : {&e.odometry, &e.loops}) {
    for (const eval::ErrorSample& s : r->errors) {
      t_lo = std::min(t_lo, s.t_s);
      t_hi = std::max(t_hi, s.t_s);
      e_hi = std::max(e_hi, s.trans_m);
    }
  }
  if (t_hi < t_lo) {  // no error samples (ground truth matched no pose): an empty panel
    t_lo = 0.0;
    t_hi = 1.0;
  } else if (t_hi == t_lo) {
    t_hi = t_lo + 1.0;
  }
  const auto px = [&](double t, double err) {
    return Eigen::Vector2d(x0 + (t - t_lo) / (t_hi - t_lo) * (x1 - x0),
                           y1 - err / e_hi * (y1 - y0));
  };
  const double step = NiceStep(e_hi / 5.0);
  for (double tick = 0.0; tick <= e_hi * 1.0001; tick += step) {
    svg.Line(x0, px(t_lo, tick).y(), x1, px(t_lo, tick).y(), {"#e6e6e6", 1.0, "none", ""});
    char b[32];
    std::snprintf(b, sizeof(b), "%g", tick);
    svg.Text(x0 - 4, px(t_lo, tick).y() + 4, b, {10.0, "end", "#555", false, 0.0});
  }
  const double t_step = NiceStep((t_hi - t_lo) / 8.0);
  for (double t = std::ceil(t_lo / t_step) * t_step; t <= t_hi; t += t_step) {
    char b[32];
    std::snprintf(b, sizeof(b), "%g", t);
    svg.Text(px(t, 0).x(), y1 + 16, b, {10.0, "middle", "#555", false, 0.0});
  }
  const auto curve = [&](const eval::EvalResult& r, const char* colour) {
    std::vector<Eigen::Vector2d> pts;
    for (const eval::ErrorSample& s : r.errors)
      pts.push_back(px(s.t_s, s.trans_m));
    if (pts.size() >= 2) svg.Polyline(pts, {colour, 1.4, "none", ""});
  };
  curve(e.odometry, "#e08214");
  curve(e.loops, "#2166ac");
  svg.Text(x0, 18,
           "translation error after alignment [m] over time [s]: odometry (orange), "
           "with loops (blue)",
           {12.0, "start", "#222", true, 0.0});
  svg.Text((x0 + x1) / 2, y1 + 34, "t [s]", {11.0, "middle", "#333", false, 0.0});
  return svg.Finish();
}

std::string LoopErrorsSvg(const slam::Pipeline& pipeline, const slam::RunEvaluation& e) {
  // With positions-only ground truth (GNSS) the translation error is the distance error.
  std::vector<double> trans_cm, rot_deg, correction_m;
  bool distance_only = false;
  for (const slam::LedgerEntry& l : e.ledger) {
    if (!l.accepted) continue;
    if (l.check.evaluated && std::isfinite(l.check.translation_error_m)) {
      trans_cm.push_back(100.0 * l.check.translation_error_m);
      rot_deg.push_back(l.check.rotation_error_deg);
    } else if (l.check.evaluated) {
      distance_only = true;
      trans_cm.push_back(100.0 * l.check.distance_error_m);
    }
    const double c = pipeline.loops()[l.loop].correction_m;
    if (std::isfinite(c)) correction_m.push_back(c);
  }
  constexpr double kW = 170.0, kH = 260.0, kGap = 70.0, kX0 = 60.0, kY0 = 50.0;
  SvgWriter svg(kX0 + 3 * (kW + kGap), kY0 + kH + 40);
  svg.Rect(0, 0, kX0 + 3 * (kW + kGap), kY0 + kH + 40, {"none", 1.0, "white", ""});
  BoxPlot(svg, kX0, kY0, kW, kH, distance_only ? "T_m_q distance error" : "T_m_q translation error",
          trans_cm, "cm");
  BoxPlot(svg, kX0 + (kW + kGap), kY0, kW, kH, "T_m_q rotation error", rot_deg, "deg");
  BoxPlot(svg, kX0 + 2 * (kW + kGap), kY0, kW, kH, "correction vs odometry", correction_m, "m");
  return svg.Finish();
}

std::string StatusHistogramSvg(const slam::Pipeline& pipeline) {
  const std::vector<std::pair<std::string, int>> counts = StatusCounts(pipeline.detections());
  int top = 1;
  for (const auto& [name, n] : counts)
    top = std::max(top, n);
  constexpr double kRow = 26.0, kLabel = 250.0, kBar = 420.0;
  SvgWriter svg(kLabel + kBar + 80, 30 + 8 * kRow);
  svg.Rect(0, 0, kLabel + kBar + 80, 30 + 8 * kRow, {"none", 1.0, "white", ""});
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const auto& [name, n] = counts[i];
    const double y = 20 + static_cast<double>(i) * kRow;
    svg.Text(kLabel - 8, y + 14, name, {11.0, "end", "#222", false, 0.0});
    const double w = kBar * n / top;
    svg.Rect(kLabel, y + 2, std::max(w, 0.5), kRow - 8,
             {"none", 1.0, i == 0 ? "#1a9850" : "#6b8fb5", ""});
    svg.Text(kLabel + w + 6, y + 14, std::to_string(n), {11.0, "start", "#222", false, 0.0});
  }
  return svg.Finish();
}

void MetricsTable(std::ostringstream& h, const slam::RunEvaluation& e,
                  const std::string& alignment) {
  const auto row = [&](const char* name, double a, double b, int digits) {
    h << "<tr><td>" << name << "</td><td>" << Cell(a, digits) << "</td><td>" << Cell(b, digits)
      << "</td></tr>\n";
  };
  const eval::EvalResult& o = e.odometry;
  const eval::EvalResult& l = e.loops;
  h << "<table class=\"metrics\"><thead><tr><th>against ground truth (alignment " << alignment
    << ")</th><th>odometry</th><th>with loops</th></tr></thead><tbody>\n";
  row("ATE RMSE [m]", o.ate.rmse, l.ate.rmse, 4);
  row("ATE median [m]", o.ate.median, l.ate.median, 4);
  row("ATE max [m]", o.ate.max, l.ate.max, 4);
  row("ATE rotation RMSE [deg]", o.ate_rot_deg.rmse, l.ate_rot_deg.rmse, 3);
  row("RPE translation RMSE [m]", o.rpe.trans.rmse, l.rpe.trans.rmse, 4);
  row("RPE rotation RMSE [deg]", o.rpe.rot_deg.rmse, l.rpe.rot_deg.rmse, 4);
  const double nan = std::nan("");
  row("KITTI t_err [%]", o.kitti ? o.kitti->t_err_pct : nan, l.kitti ? l.kitti->t_err_pct : nan, 3);
  row("KITTI r_err [deg/100 m]", o.kitti ? o.kitti->r_err_deg_per_100m : nan,
      l.kitti ? l.kitti->r_err_deg_per_100m : nan, 3);
  h << "<tr><td>poses matched</td><td>" << o.matched << "</td><td>" << l.matched
    << "</td></tr>\n</tbody></table>\n";
}

/// The ledger: loops with a pose (accepted, or rejected by the consistency test, the odometry
/// evidence or the backend; injected false loops marked),
/// or, with `geometry_failed`, the candidates the geometric check refused.
void LedgerTable(std::ostringstream& h, const slam::Pipeline& pipeline, const RunInfo& info,
                 bool geometry_failed) {
  h << "<table " << (geometry_failed ? "" : "id=\"ledger\" ") << "class=\"sortable\"><thead><tr>";
  for (const char* col :
       {"query", "match", "t query [s]", "t match [s]", "decision", "verdict", "ATE with [m]",
        "ATE without [m]", "correction [m]", "chi2", "inliers", "error [cm]", "reason"}) {
    h << "<th>" << col << "</th>";
  }
  h << "</tr></thead><tbody>\n";
  const std::vector<slam::LoopCandidate>& loops = pipeline.loops();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const slam::LoopCandidate& c = loops[i];
    if ((c.decision == slam::LoopDecision::kRejectedGeometry) != geometry_failed) continue;
    const slam::LedgerEntry* e = nullptr;
    if (info.evaluation) {
      for (const slam::LedgerEntry& l : info.evaluation->ledger)
        if (l.loop == i) e = &l;
    }
    const std::string verdict = e ? e->verdict : "unknown";
    h << "<tr class=\"" << ToString(c.decision) << "\"><td>" << c.result.query_id << "</td><td>"
      << c.result.match_id << "</td><td>" << Cell(c.result.query_t_s, 2) << "</td><td>"
      << Cell(c.result.match_t_s, 2) << "</td><td>" << ToString(c.decision)
      << (c.injected ? " (injected)" : "")
      << "</td><td style=\"color:" << VerdictColour(verdict, true) << "\">" << verdict
      << "</td><td>" << (e ? Cell(e->ate_with, 4) : "&ndash;") << "</td><td>"
      << (e ? Cell(e->ate_without, 4) : "&ndash;") << "</td><td>" << Cell(c.correction_m, 3)
      << "</td><td>" << Cell(c.chi2, 2) << "</td><td>" << c.result.inliers << "</td><td>"
      << (e && e->check.evaluated ? Cell(100.0 * e->check.translation_error_m, 2) : "&ndash;")
      << "</td><td>" << XmlEscape(c.reason) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
}

constexpr const char* kStyle =
    R"(body{font-family:sans-serif;margin:24px;color:#222;max-width:1200px}
h1{font-size:22px}h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ddd}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ddd;padding:3px 7px;
text-align:right}td:last-child{text-align:left}th{background:#f2f2f2;cursor:pointer}
tr.rejected_consistency,tr.rejected_odometry,tr.rejected_backend,tr.rejected_geometry{color:#777}
pre{background:#f7f7f7;padding:10px;font-size:12px;overflow:auto;max-height:420px}
.summary td{text-align:left}svg{display:block;margin:8px 0})";

// Click a header to sort the ledger by that column (numbers numerically, again to reverse).
constexpr const char* kScript = R"(
(function () {
  function key(cell) {
    var t = cell.textContent.trim();
    var n = parseFloat(t);
    return isNaN(n) ? t : n;
  }
  document.querySelectorAll('table.sortable').forEach(function (table) {
    var heads = table.querySelectorAll('thead th');
    heads.forEach(function (th, col) {
      th.addEventListener('click', function () {
        var body = table.tBodies[0];
        var rows = Array.prototype.slice.call(body.rows);
        var dir = th.getAttribute('data-dir') === 'asc' ? -1 : 1;
        heads.forEach(function (h) { h.removeAttribute('data-dir'); });
        th.setAttribute('data-dir', dir === 1 ? 'asc' : 'desc');
        rows.sort(function (a, b) {
          var x = key(a.cells[col]), y = key(b.cells[col]);
          if (typeof x === typeof y) return x < y ? -dir : x > y ? dir : 0;
          return typeof x === 'number' ? -dir : dir;
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
  });
  document.body.setAttribute('data-report-ready', String(document.querySelectorAll('svg').length));
})();
)";

}  // namespace

std::string ReportHtml(const slam::Pipeline& pipeline, const RunInfo& info) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>furrow run: "
    << XmlEscape(info.input) << "</title>\n<style>" << kStyle << "</style></head>\n<body>\n";
  h << "<h1>furrow run: " << XmlEscape(info.input) << "</h1>\n<table class=\"summary\"><tbody>\n";
  const auto fact = [&](const std::string& k, const std::string& v) {
    h << "<tr><td>" << k << "</td><td>" << v << "</td></tr>\n";
  };
  fact("input", XmlEscape(info.input) + " (" + XmlEscape(info.kind) + ")");
  fact("frames", std::to_string(info.frames) + " (" + std::to_string(TrackedFrames(pipeline)) +
                     " tracked, " + std::to_string(LostFrames(pipeline)) + " lost, " +
                     std::to_string(info.unreadable) + " unreadable)");
  fact("tracking segments", std::to_string(Segments(pipeline)));
  fact("keyframes", std::to_string(pipeline.keyframes().size()));
  fact("stereo rectification (right camera residual)",
       XmlEscape(pipeline.rectification().Describe()));
  fact("distance", Cell(LengthM(pipeline, info), 1) + " m");
  fact("loops", std::to_string(pipeline.loops().size()) + " verified candidates, " +
                    std::to_string(AcceptedLoops(pipeline)) + " accepted, " +
                    std::to_string(RejectedLoops(pipeline)) + " rejected");
  if (info.evaluation) {
    fact("ATE RMSE", Cell(info.evaluation->odometry.ate.rmse, 4) + " m odometry &rarr; " +
                         Cell(info.evaluation->loops.ate.rmse, 4) + " m with loops");
  }
  if (info.evaluation) {
    const auto pct = [](const std::optional<double>& v) {
      return v ? Cell(100.0 * *v, 1) + " %" : std::string("n/a");
    };
    const eval::LoopMetrics& d = info.evaluation->detected;
    const eval::LoopMetrics& a = info.evaluation->accepted;
    fact("loop detector (as furrow loops)",
         std::to_string(d.detections) + " detections, " + std::to_string(d.correct) + " correct, " +
             std::to_string(d.wrong) + " wrong: precision " + pct(d.precision) + ", recall " +
             pct(d.recall) + " of " + std::to_string(d.revisit_keyframes) +
             " revisiting keyframes");
    fact("accepted loops", std::to_string(a.correct) + " correct, " + std::to_string(a.wrong) +
                               " wrong: precision " + pct(a.precision) + ", recall " +
                               pct(a.recall));
  }
  fact("vocabulary", info.vocabulary.empty() ? "none (loops off)"
                                             : XmlEscape(info.vocabulary) + " (checksum " +
                                                   info.vocabulary_checksum + ")");
  fact("real-time factor", Cell(RealtimeFactor(info), 2) + " (" + Cell(info.wall_s, 1) + " s for " +
                               Cell(info.data_s, 1) + " s of data)");
  h << "</tbody></table>\n";
  for (const std::string& w : info.warnings)
    h << "<p class=\"warning\">warning: " << XmlEscape(w) << "</p>\n";
  if (info.evaluation) {
    h << "<h2>Error with and without loops</h2>\n";
    MetricsTable(h, *info.evaluation, info.alignment);
  } else {
    h << "<p>No ground truth: no error metrics and no ledger verdicts.</p>\n";
  }
  h << "<h2>Trajectories from above</h2>\n" << Inline(MapSvg(CollectMap(pipeline, info)));
  if (info.evaluation) {
    h << "<h2>Error over time</h2>\n" << Inline(ErrorOverTimeSvg(*info.evaluation));
  }
  h << "<h2>Loop ledger</h2>\n<p>Every verified loop (a relative pose from the geometric "
       "check), accepted or rejected. ATE with / without: the final trajectory's ATE RMSE with "
       "the loop and without it "
       "(leave-one-out re-optimisation for accepted loops; for rejected ones, the graph had the "
       "loop been accepted). Click a header to sort.</p>\n";
  LedgerTable(h, pipeline, info, false);
  const auto failed = std::count_if(pipeline.loops().begin(), pipeline.loops().end(),
                                    [](const slam::LoopCandidate& c) {
                                      return c.decision == slam::LoopDecision::kRejectedGeometry;
                                    });
  h << "<details><summary>" << failed
    << " candidates failed the geometric check (no pose, never in the graph)</summary>\n";
  LedgerTable(h, pipeline, info, true);
  h << "</details>\n";
  if (info.evaluation) {
    h << "<h2>Errors of the accepted loops</h2>\n"
      << Inline(LoopErrorsSvg(pipeline, *info.evaluation));
  }
  h << "<h2>Loop detector status per keyframe</h2>\n" << Inline(StatusHistogramSvg(pipeline));
  h << "<h2>Timings</h2>\n<table><thead><tr><th>stage</th><th>count</th><th>median "
       "[ms]</th><th>p95 [ms]</th><th>total [s]</th></tr></thead><tbody>\n";
  for (const StageStats& s : pipeline.timer().Stats()) {
    h << "<tr><td>" << XmlEscape(s.stage) << "</td><td>" << s.ms.count << "</td><td>"
      << Cell(s.ms.median, 2) << "</td><td>" << Cell(s.ms.p95, 2) << "</td><td>"
      << Cell(s.ms.total / 1000.0, 2) << "</td></tr>\n";
  }
  h << "</tbody></table>\n<h2>Configuration (run.yaml)</h2>\n<pre>" << XmlEscape(RunYaml(info))
    << "</pre>\n<script>" << kScript << "</script>\n</body></html>\n";
  return h.str();
}

}  // namespace furrow::report

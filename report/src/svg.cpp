#include "furrow/report/svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "furrow/core/format.hpp"
#include "furrow/core/statistics.hpp"

namespace furrow::report {
namespace {

/// An SVG coordinate or length: one decimal.
std::string Num(double v) {
  return Fixed(v, 1);
}

std::string Attributes(const SvgStyle& style) {
  std::string a = " stroke=\"" + style.stroke + "\" fill=\"" + style.fill + "\"";
  if (style.stroke != "none") a += " stroke-width=\"" + Num(style.stroke_width) + "\"";
  if (!style.dash.empty()) a += " stroke-dasharray=\"" + style.dash + "\"";
  return a;
}

// Layout of the trajectory plot, px.
constexpr double kPanel = 460.0;  // square plot area of one panel
constexpr double kLeft = 66.0, kRight = 18.0, kTop = 40.0, kBottom = 46.0;
constexpr double kHeader = 70.0, kFooter = 72.0;
constexpr std::size_t kColumns = 3;
constexpr int kColourBins = 64;

// Metres in the plot plane to pixels of one panel; equal scale on both axes, y up.
struct View {
  double x0 = 0.0, y0 = 0.0;  // panel's top-left corner, px
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double px_per_m = 1.0;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const {
    return {x0 + kPanel / 2 + (p.x() - centre_m.x()) * px_per_m,
            y0 + kPanel / 2 - (p.y() - centre_m.y()) * px_per_m};
  }
  double HalfSpanM() const { return kPanel / 2 / px_per_m; }
};

View MakeView(const TrajectoryPlot& plot, double x0, double y0) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  const auto extend = [&](const std::vector<Eigen::Vector2d>& points) {
    for (const Eigen::Vector2d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  };
  extend(plot.reference_m);
  for (const PlotEstimate& e : plot.estimates)
    extend(e.points_m);
  View view;
  view.x0 = x0;
  view.y0 = y0;
  if (!(lo.x() <= hi.x())) return view;
  view.centre_m = 0.5 * (lo + hi);
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-3});
  view.px_per_m = kPanel / (1.08 * span);
  return view;
}

std::string TickLabel(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return Fixed(std::abs(v) < 0.5 * step ? 0.0 : v, decimals);
}

void DrawAxes(SvgWriter& svg, const View& view, const TrajectoryPlot& plot) {
  const double step = NiceStep(2 * view.HalfSpanM() / 6);
  const SvgStyle grid{"#e4e4e4", 1.0, "none", ""};
  const SvgTextStyle label{11.0, "middle", "#444", false, 0.0};
  for (int axis = 0; axis < 2; ++axis) {
    const double c = view.centre_m[axis], half = view.HalfSpanM();
    for (double v = std::ceil((c - half) / step) * step; v <= c + half; v += step) {
      const Eigen::Vector2d p = view(axis == 0 ? Eigen::Vector2d(v, view.centre_m.y())
                                               : Eigen::Vector2d(view.centre_m.x(), v));
      if (axis == 0) {
        svg.Line(p.x(), view.y0, p.x(), view.y0 + kPanel, grid);
        svg.Text(p.x(), view.y0 + kPanel + 15, TickLabel(v, step), label);
      } else {
        svg.Line(view.x0, p.y(), view.x0 + kPanel, p.y(), grid);
        SvgTextStyle right = label;
        right.anchor = "end";
        svg.Text(view.x0 - 5, p.y() + 4, TickLabel(v, step), right);
      }
    }
  }
  svg.Rect(view.x0, view.y0, kPanel, kPanel, {"#888", 1.0, "none", ""});
  const SvgTextStyle axis_label{12.0, "middle", "#222", false, 0.0};
  svg.Text(view.x0 + kPanel / 2, view.y0 + kPanel + 34, plot.x_axis + " [m]", axis_label);
  SvgTextStyle vertical = axis_label;
  vertical.rotate_deg = -90.0;
  svg.Text(view.x0 - 48, view.y0 + kPanel / 2, plot.y_axis + " [m]", vertical);
}

void DrawScaleBar(SvgWriter& svg, const View& view) {
  const double metres = NiceStep(2 * view.HalfSpanM() / 5);
  const double x = view.x0 + 14, y = view.y0 + kPanel - 14, w = metres * view.px_per_m;
  const SvgStyle bar{"#111", 2.5, "none", ""};
  svg.Line(x, y, x + w, y, bar);
  svg.Line(x, y - 5, x, y + 3, {"#111", 1.5, "none", ""});
  svg.Line(x + w, y - 5, x + w, y + 3, {"#111", 1.5, "none", ""});
  svg.Text(x + w / 2, y - 7, TickLabel(metres, metres) + " m", {11.0, "middle", "#111", true, 0.0});
}

// Segment i joins points i and i + 1; consecutive segments of one colour bin are one polyline.
void DrawEstimate(SvgWriter& svg, const View& view, const PlotEstimate& estimate,
                  double max_error) {
  const std::size_t n = std::min(estimate.points_m.size(), estimate.error_m.size());
  if (n < 2) return;
  const auto bin_of = [&](std::size_t i) {
    const double e = 0.5 * (estimate.error_m[i] + estimate.error_m[i + 1]) / max_error;
    return static_cast<int>(std::lround(std::clamp(e, 0.0, 1.0) * (kColourBins - 1)));
  };
  std::size_t start = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (i + 1 < n && bin_of(i) == bin_of(start)) continue;
    std::vector<Eigen::Vector2d> px;
    for (std::size_t k = start; k <= i; ++k)
      px.push_back(view(estimate.points_m[k]));
    svg.Polyline(px, {ColourMap(bin_of(start) / (kColourBins - 1.0)), 2.2, "none", ""});
    start = i;
  }
}

void DrawReference(SvgWriter& svg, const View& view, const std::vector<Eigen::Vector2d>& ref) {
  std::vector<Eigen::Vector2d> px;
  for (const Eigen::Vector2d& p : ref)
    px.push_back(view(p));
  svg.Polyline(px, {"#777", 1.4, "none", "6 4"});
  if (!px.empty()) svg.Circle(px.front().x(), px.front().y(), 4.5, {"#111", 1.5, "white", ""});
}

void DrawLegend(SvgWriter& svg, double x, double y) {
  const SvgTextStyle text{12.0, "start", "#222", false, 0.0};
  svg.Line(x, y, x + 36, y, {"#777", 1.4, "none", "6 4"});
  svg.Text(x + 44, y + 4, "reference", text);
  svg.GradientRect(x + 140, y - 2, 36, 4, {ColourMap(0.0), ColourMap(0.5), ColourMap(1.0)});
  svg.Text(x + 184, y + 4, "estimate, coloured by its error (scale below)", text);
  svg.Circle(x + 470, y, 4.5, {"#111", 1.5, "white", ""});
  svg.Text(x + 480, y + 4, "start", text);
}

void DrawColourBar(SvgWriter& svg, double x, double y, double max_error, const std::string& label) {
  std::vector<std::string> colours;
  for (int i = 0; i <= 8; ++i)
    colours.push_back(ColourMap(i / 8.0));
  const double w = 320.0;
  svg.GradientRect(x, y, w, 14, colours);
  const double step = NiceStep(max_error / 4);
  const SvgTextStyle tick{11.0, "middle", "#444", false, 0.0};
  for (double v = 0.0; v <= max_error * (1 + 1e-9); v += step) {
    svg.Line(x + w * v / max_error, y + 14, x + w * v / max_error, y + 18, {"#444", 1, "none", ""});
    svg.Text(x + w * v / max_error, y + 30, TickLabel(v, step), tick);
  }
  char max_label[48];
  std::snprintf(max_label, sizeof(max_label), "max %.3g", max_error);
  svg.Text(x + w, y - 4, max_label, {11.0, "end", "#222", true, 0.0});
  svg.Text(x + w + 12, y + 12, label, {12.0, "start", "#222", false, 0.0});
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width_px, double height_px) : width_(width_px), height_(height_px) {}

void SvgWriter::Rect(double x, double y, double w, double h, const SvgStyle& style) {
  body_ += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" +
           Num(h) + "\"" + Attributes(style) + "/>\n";
}

void SvgWriter::Line(double x1, double y1, double x2, double y2, const SvgStyle& style) {
  body_ += "<line x1=\"" + Num(x1) + "\" y1=\"" + Num(y1) + "\" x2=\"" + Num(x2) + "\" y2=\"" +
           Num(y2) + "\"" + Attributes(style) + "/>\n";
}

void SvgWriter::Polyline(const std::vector<Eigen::Vector2d>& points_px, const SvgStyle& style) {
  if (points_px.empty()) return;
  body_ += "<polyline points=\"";
  for (std::size_t i = 0; i < points_px.size(); ++i) {
    body_ += (i ? " " : "") + Num(points_px[i].x()) + "," + Num(points_px[i].y());
  }
  body_ += "\"" + Attributes(style) + " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void SvgWriter::Circle(double cx, double cy, double r, const SvgStyle& style) {
  body_ += "<circle cx=\"" + Num(cx) + "\" cy=\"" + Num(cy) + "\" r=\"" + Num(r) + "\"" +
           Attributes(style) + "/>\n";
}

void SvgWriter::Text(double x, double y, const std::string& text, const SvgTextStyle& style) {
  body_ += "<text x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" font-size=\"" + Num(style.size) +
           "\" text-anchor=\"" + style.anchor + "\" fill=\"" + style.fill + "\"";
  if (style.bold) body_ += " font-weight=\"bold\"";
  if (style.rotate_deg != 0.0) {
    body_ += " transform=\"rotate(" + Num(style.rotate_deg) + " " + Num(x) + " " + Num(y) + ")\"";
  }
  body_ += ">" + XmlEscape(text) + "</text>\n";
}

void SvgWriter::GradientRect(double x, double y, double w, double h,
                             const std::vector<std::string>& colours) {
  const std::string id = "gradient" + std::to_string(gradients_++);
  defs_ += "<linearGradient id=\"" + id + "\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">\n";
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const double offset = colours.size() > 1 ? static_cast<double>(i) / (colours.size() - 1) : 0;
    defs_ +=
        "<stop offset=\"" + std::to_string(offset) + "\" stop-color=\"" + colours[i] + "\"/>\n";
  }
  defs_ += "</linearGradient>\n";
  body_ += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y) + "\" width=\"" + Num(w) + "\" height=\"" +
           Num(h) + "\" fill=\"url(#" + id + ")\" stroke=\"#666\" stroke-width=\"0.5\"/>\n";
}

std::string SvgWriter::Finish() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         Num(width_) + "\" height=\"" + Num(height_) + "\" viewBox=\"0 0 " + Num(width_) + " " +
         Num(height_) + "\" font-family=\"Helvetica, Arial, sans-serif\">\n<defs>\n" + defs_ +
         "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

std::string ColourMap(double s) {
  // viridis at 0, 1/8, ..., 1.
  static constexpr std::array<std::array<double, 3>, 9> kStops = {{{68, 1, 84},
                                                                   {71, 44, 122},
                                                                   {59, 81, 139},
                                                                   {44, 113, 142},
                                                                   {33, 144, 141},
                                                                   {39, 173, 129},
                                                                   {92, 200, 99},
                                                                   {170, 220, 50},
                                                                   {253, 231, 37}}};
  const double x = std::clamp(std::isfinite(s) ? s : 0.0, 0.0, 1.0) * (kStops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kStops.size() - 2);
  const double f = x - static_cast<double>(i);
  char buffer[8];
  const auto channel = [&](int c) {
    return static_cast<int>(std::lround(kStops[i][c] * (1 - f) + kStops[i + 1][c] * f));
  };
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", channel(0), channel(1), channel(2));
  return buffer;
}

double NiceStep(double approx) {
  if (!(approx > 0.0) || !std::isfinite(approx)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(approx)));
  const double m = approx / power;
  return power * (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0);
}

std::string RenderTrajectoryPlot(const TrajectoryPlot& plot) {
  const std::size_t panels = std::max<std::size_t>(plot.estimates.size(), 1);
  const std::size_t columns = std::min(panels, kColumns), rows = (panels + kColumns - 1) / kColumns;
  const double cell_w = kLeft + kPanel + kRight, cell_h = kTop + kPanel + kBottom;
  const double width = std::max(20 + columns * cell_w, 700.0);
  SvgWriter svg(width, kHeader + rows * cell_h + kFooter);
  svg.Text(20, 28, plot.title, {16.0, "start", "#111", true, 0.0});
  DrawLegend(svg, 26, 52);

  double max_error = 0.0;
  for (const PlotEstimate& e : plot.estimates) {
    for (const double v : e.error_m) {
      if (std::isfinite(v)) max_error = std::max(max_error, v);
    }
  }
  if (!(max_error > 0.0)) max_error = 1.0;
  for (std::size_t k = 0; k < panels; ++k) {
    const double x0 = 20 + (k % kColumns) * cell_w + kLeft;
    const double y0 = kHeader + (k / kColumns) * cell_h + kTop;
    const View view = MakeView(plot, x0, y0);
    DrawAxes(svg, view, plot);
    DrawReference(svg, view, plot.reference_m);
    if (k < plot.estimates.size()) {
      svg.Text(x0, y0 - 10, plot.estimates[k].label, {13.0, "start", "#111", true, 0.0});
      DrawEstimate(svg, view, plot.estimates[k], max_error);
    }
    DrawScaleBar(svg, view);
  }
  DrawColourBar(svg, 20 + kLeft, kHeader + rows * cell_h + 16, max_error, plot.error_label);
  return svg.Finish();
}

/// One box plot panel: box q1..q3, median, whiskers to the extremes, the points beside it.
void BoxPlot(SvgWriter& svg, double x, double y, double w, double h, const std::string& title,
             const std::vector<double>& values, const char* unit) {
  svg.Rect(x, y, w, h, {"#bbb", 1.0, "#fafafa", ""});
  SvgTextStyle t;
  t.anchor = "middle";
  t.bold = true;
  svg.Text(x + w / 2, y - 8, title + " [" + unit + "]", t);
  if (values.empty()) {
    svg.Text(x + w / 2, y + h / 2, "no samples", {12.0, "middle", "#888", false, 0.0});
    return;
  }
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  const SampleStats s = Summarise(v);
  const double q1 = SortedPercentile(v, 25.0), q3 = SortedPercentile(v, 75.0);
  // The axis ends at the largest sample or, with far outliers (a wrong loop's metres beside
  // millimetres), at q3 + 3 IQR; samples beyond are drawn on the top edge and counted.
  const double iqr = q3 - q1;
  const double top = std::max(1e-12, std::min(v.back(), q3 + 3.0 * iqr)) * 1.08;
  const auto py = [&](double value) { return y + h - std::min(value, top) / top * h; };
  const long above = std::count_if(v.begin(), v.end(), [&](double value) { return value > top; });
  if (above > 0) {
    svg.Text(x + w - 4, y + 14, std::to_string(above) + " above the axis",
             {10.0, "end", "#c33", false, 0.0});
  }
  const double step = NiceStep(top / 5.0);
  for (double tick = 0.0; tick <= top; tick += step) {
    svg.Line(x, py(tick), x + w, py(tick), {"#e4e4e4", 1.0, "none", ""});
    svg.Text(x - 4, py(tick) + 4, General(tick, 6), {10.0, "end", "#555", false, 0.0});
  }
  const double cx = x + w * 0.38, half = w * 0.16;
  svg.Line(cx, py(v.front()), cx, py(v.back()), {"#333", 1.0, "none", ""});
  svg.Rect(cx - half, py(q3), 2 * half, py(q1) - py(q3), {"#333", 1.0, "#cfe0ef", ""});
  svg.Line(cx - half, py(s.median), cx + half, py(s.median), {"#c33", 2.0, "none", ""});
  for (double value : v)
    svg.Circle(x + w * 0.75, py(value), 1.6, {"none", 1.0, "#4a7ab0", ""});
  svg.Text(x + w / 2, y + h + 16,
           "n " + std::to_string(s.count) + ", median " + General(s.median, 3) + ", max " +
               General(s.max, 3),
           {10.0, "middle", "#333", false, 0.0});
}

}  // namespace furrow::report

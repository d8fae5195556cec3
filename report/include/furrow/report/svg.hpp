// A small SVG writer (furrow needs no plotting dependency) and the top-down trajectory plot drawn
// by `furrow eval --plot` and the run report. In: points in metres in a plane of the reference
// world. Out: a complete SVG document as a string; the caller writes it (atomically).
// Pixel coordinates have their origin top-left with y down; the plot flips y so that up is up.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace furrow::report {

struct SvgStyle {
  std::string stroke = "none";  ///< colour, e.g. "#444" or "none"
  double stroke_width = 1.0;    ///< px
  std::string fill = "none";
  std::string dash;  ///< stroke-dasharray, e.g. "6 4"; empty for solid
};

struct SvgTextStyle {
  double size = 12.0;            ///< px
  std::string anchor = "start";  ///< start, middle or end
  std::string fill = "#222";
  bool bold = false;
  double rotate_deg = 0.0;  ///< about the anchor point
};

/// Text with &, <, > and " escaped for XML and HTML.
std::string XmlEscape(const std::string& text);

class SvgWriter {
 public:
  SvgWriter(double width_px, double height_px);

  void Rect(double x, double y, double w, double h, const SvgStyle& style);
  void Line(double x1, double y1, double x2, double y2, const SvgStyle& style);
  void Polyline(const std::vector<Eigen::Vector2d>& points_px, const SvgStyle& style);
  void Circle(double cx, double cy, double r, const SvgStyle& style);
  void Text(double x, double y, const std::string& text, const SvgTextStyle& style = {});
  /// A horizontal gradient bar from `colours` (evenly spaced stops), for colour legends.
  void GradientRect(double x, double y, double w, double h,
                    const std::vector<std::string>& colours);

  /// The whole document.
  std::string Finish() const;

 private:
  double width_, height_;
  std::string defs_, body_;
  int gradients_ = 0;
};

/// Perceptually uniform colour map (viridis, interpolated), s in [0, 1] -> "#rrggbb".
std::string ColourMap(double s);
/// 1, 2 or 5 times a power of ten, close to `approx` (> 0).
double NiceStep(double approx);

/// One estimate drawn in its own panel, coloured by its per-point error.
struct PlotEstimate {
  std::string label;                      ///< panel title, e.g. file name and ATE
  std::vector<Eigen::Vector2d> points_m;  ///< estimate in the reference world, plot plane
  std::vector<double> error_m;            ///< per point, same size as points_m
};

struct TrajectoryPlot {
  std::string title;
  std::string x_axis = "x", y_axis = "y";  ///< axis names; "[m]" is appended
  std::string error_label = "error [m]";   ///< caption of the colour bar
  std::vector<Eigen::Vector2d> reference_m;
  std::vector<PlotEstimate> estimates;  ///< one panel each, one colour scale for all
};

/// Panels side by side (up to three a row) with equal metric scale in x and y, grid and ticks in
/// metres, reference dashed grey with its start marked, a legend, a colour bar and a scale bar.
std::string RenderTrajectoryPlot(const TrajectoryPlot& plot);

/// A box plot panel at (x, y), w x h px: box q1..q3, median, whiskers to the extremes, the
/// samples beside it, titled "title [unit]"; far outliers (beyond q3 + 3 IQR) on the top edge.
void BoxPlot(SvgWriter& svg, double x, double y, double w, double h, const std::string& title,
             const std::vector<double>& values, const char* unit);

}  // namespace furrow::report

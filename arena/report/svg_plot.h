// Small inline-SVG plots for the HTML reports: a line plot (the regret
// curves of section 5.4 with their bands, play-weight trajectories) and a forest plot (the A/B
// differences B - A with their intervals). Plain structs in, one SVG element out, to be pasted
// into a page: no script, no external font or URL.
//
// The output is deterministic: coordinates are written with at most two decimals, tick labels
// with the decimals their step needs, series in the order given with colours from a fixed
// palette. Points with a NaN or infinite coordinate are left out (a band point when its low or
// high is not finite), so no "nan" or "inf" ever reaches the page; a plot with nothing to draw
// is a figure that says "no data".
//
// Layout: the sizes below are fixed so that a reader (or a test) can map data to pixels. The
// plot area of a line plot spans x from kPlotLeftPx to kPlotWidthPx - kPlotRightPx and y from
// kPlotTopPx to kPlotHeightPx - kPlotBottomPx; each axis runs between its outer ticks
// (nice_axis), data x to the right, data y up. The legend sits below, one row per two series,
// making the picture taller but leaving the plot area where it is. A forest plot has one row
// per entry (kForestRowPx high, from kPlotTopPx down), the labels left of kForestLeftPx, and an
// x axis symmetric about zero so that the zero line is always in the middle.
#pragma once

#include <string>
#include <vector>

namespace arena {

inline constexpr double kPlotWidthPx = 640.0;
inline constexpr double kPlotHeightPx = 320.0;  // a line plot without its legend
inline constexpr double kPlotLeftPx = 64.0;     // room for the y tick labels and axis label
inline constexpr double kPlotRightPx = 16.0;
inline constexpr double kPlotTopPx = 32.0;     // the title
inline constexpr double kPlotBottomPx = 48.0;  // x tick labels and axis label
inline constexpr double kLegendRowPx = 18.0;
inline constexpr double kForestLeftPx = 176.0;  // the row labels
inline constexpr double kForestRowPx = 26.0;

struct PlotPoint {
  double x = 0.0;
  double y = 0.0;
};

struct PlotSeries {
  std::string name;
  std::vector<PlotPoint> points;  // drawn in this order, joined by straight lines
  // A band around the line: low[i] and high[i] at points[i].x. Empty for none; a band whose
  // sizes differ from the points' is not drawn.
  std::vector<double> low;
  std::vector<double> high;
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  bool x_counts = false;  // x is a count (selections): ticks at whole numbers only
};

// An axis with ticks at round numbers: a step of 1, 2 or 5 times a power of ten giving about
// `target` intervals over [lo, hi]; min and max are the outer ticks (lo and hi rounded out).
// A zero-width range is widened (by 10 % of the value, or 1 around 0) first; non-finite bounds
// give [0, 1]. The step is at least `min_step` (1 for counts).
struct PlotAxis {
  double min = 0.0;
  double max = 1.0;
  double step = 0.2;
  std::vector<double> ticks;
};
PlotAxis nice_axis(double lo, double hi, int target = 5, double min_step = 0.0);

// A number as SVG coordinates are written: at most two decimals, trailing zeros dropped, never
// "-0" ("344", "12.5", "-3.25").
std::string svg_number(double v);

std::string line_plot_svg(const LinePlot& plot);

struct ForestRow {
  std::string label;
  double estimate = 0.0;
  double low = 0.0;  // the interval; not drawn when either end is not finite
  double high = 0.0;
};

struct ForestPlot {
  std::string title;
  std::string x_label;
  std::vector<ForestRow> rows;  // top to bottom
};

std::string forest_plot_svg(const ForestPlot& plot);

}  // namespace arena

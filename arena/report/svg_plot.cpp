// Inline-SVG line and forest plots (svg_plot.h).
#include "arena/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "arena/io/html_escape.h"

namespace arena {

namespace {

// Tableau 10: distinguishable, and readable when printed in grey.
constexpr const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr std::size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];
constexpr int kLegendColumns = 2;

const char* colour(std::size_t i) {
  return kPalette[i % kPaletteSize];
}

bool finite(double v) {
  return std::isfinite(v);
}

// A tick value with the decimals its step needs ("0.2", "10", "-1.5"), never "-0".
std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool any = false;
  void add(double v) {
    if (!finite(v)) return;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
};

bool has_band(const PlotSeries& s) {
  return !s.low.empty() && s.low.size() == s.points.size() && s.high.size() == s.points.size();
}

std::string svg_open(double width, double height, const std::string& title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" + svg_number(width) +
         "\" height=\"" + svg_number(height) + "\" viewBox=\"0 0 " + svg_number(width) + " " +
         svg_number(height) +
         "\" font-family=\"sans-serif\" font-size=\"12\" role=\"img\">\n<title>" +
         xml_escaped(title) + "</title>\n<text class=\"title\" x=\"" + svg_number(width / 2) +
         "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">" +
         xml_escaped(title) + "</text>\n";
}

std::string no_data_svg(const std::string& title) {
  return svg_open(kPlotWidthPx, 96, title) + "<text class=\"no-data\" x=\"" +
         svg_number(kPlotWidthPx / 2) +
         "\" y=\"60\" text-anchor=\"middle\" fill=\"#666666\">no data</text>\n</svg>\n";
}

// Data to pixels over a plot area.
struct Frame {
  PlotAxis x, y;
  double left = 0, right = 0, top = 0, bottom = 0;  // the plot area, in pixels
  double px(double v) const { return left + (v - x.min) / (x.max - x.min) * (right - left); }
  double py(double v) const { return top + (y.max - v) / (y.max - y.min) * (bottom - top); }
};

std::string point_text(double x, double y) {
  return svg_number(x) + "," + svg_number(y);
}

std::string line(double x1, double y1, double x2, double y2, const std::string& attributes) {
  return "<line " + attributes + " x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) +
         "\" x2=\"" + svg_number(x2) + "\" y2=\"" + svg_number(y2) + "\"/>\n";
}

std::string text(double x, double y, const std::string& anchor, const std::string& cls,
                 const std::string& content, const std::string& extra = "") {
  return "<text class=\"" + cls + "\" x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) +
         "\" text-anchor=\"" + anchor + "\"" + extra + ">" + xml_escaped(content) + "</text>\n";
}

std::string x_axis(const Frame& f, const std::string& label, double label_y) {
  std::string out;
  for (const double t : f.x.ticks) {
    const double x = f.px(t);
    out += line(x, f.top, x, f.bottom, "class=\"grid\" stroke=\"#e0e0e0\"");
    out += text(x, f.bottom + 16, "middle", "tick", tick_label(t, f.x.step));
  }
  if (!label.empty()) out += text((f.left + f.right) / 2, label_y, "middle", "axis-label", label);
  return out;
}

std::string band_polygon(const Frame& f, const PlotSeries& s, std::size_t index) {
  std::string upper, lower;
  std::vector<std::string> lower_points;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const PlotPoint& p = s.points[i];
    if (!finite(p.x) || !finite(s.low[i]) || !finite(s.high[i])) continue;
    if (!upper.empty()) upper += ' ';
    upper += point_text(f.px(p.x), f.py(s.high[i]));
    lower_points.push_back(point_text(f.px(p.x), f.py(s.low[i])));
  }
  if (lower_points.size() < 2) return "";
  for (auto it = lower_points.rbegin(); it != lower_points.rend(); ++it) upper += ' ' + *it;
  return "<polygon class=\"band\" data-series=\"" + xml_escaped(s.name) + "\" points=\"" + upper +
         "\" fill=\"" + colour(index) + "\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
}

std::string series_line(const Frame& f, const PlotSeries& s, std::size_t index) {
  std::string points;
  std::size_t n = 0;
  std::optional<PlotPoint> only;
  for (const PlotPoint& p : s.points) {
    if (!finite(p.x) || !finite(p.y)) continue;
    if (n++ > 0) points += ' ';
    points += point_text(f.px(p.x), f.py(p.y));
    only = p;
  }
  if (n == 0) return "";
  std::string out = "<polyline class=\"series\" data-series=\"" + xml_escaped(s.name) +
                    "\" points=\"" + points + "\" fill=\"none\" stroke=\"" + colour(index) +
                    "\" stroke-width=\"1.5\"/>\n";
  // A single point is no line: mark it.
  if (n == 1) {
    out += "<circle cx=\"" + svg_number(f.px(only->x)) + "\" cy=\"" + svg_number(f.py(only->y)) +
           "\" r=\"3\" fill=\"" + colour(index) + "\"/>\n";
  }
  return out;
}

}  // namespace

std::string svg_number(double v) {
  if (!finite(v)) return "0";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

PlotAxis nice_axis(double lo, double hi, int target, double min_step) {
  PlotAxis a;
  if (!finite(lo) || !finite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / magnitude;
  const double factor = r <= 1 + 1e-9 ? 1 : r <= 2 + 1e-9 ? 2 : r <= 5 + 1e-9 ? 5 : 10;
  a.step = std::max(factor * magnitude, min_step);
  const double first = std::floor(lo / a.step + 1e-9);
  const double last = std::ceil(hi / a.step - 1e-9);
  for (double k = first; k <= last + 0.5; k += 1.0) {
    const double t = k * a.step;
    a.ticks.push_back(std::fabs(t) < a.step * 1e-9 ? 0.0 : t);
  }
  a.min = a.ticks.front();
  a.max = a.ticks.back();
  return a;
}

std::string line_plot_svg(const LinePlot& plot) {
  Range xr, yr;
  for (const PlotSeries& s : plot.series) {
    const bool band = has_band(s);
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const PlotPoint& p = s.points[i];
      if (!finite(p.x)) continue;
      if (finite(p.y)) {
        xr.add(p.x);
        yr.add(p.y);
      }
      if (band && finite(s.low[i]) && finite(s.high[i])) {
        xr.add(p.x);
        yr.add(s.low[i]);
        yr.add(s.high[i]);
      }
    }
  }
  if (!xr.any || !yr.any) return no_data_svg(plot.title);

  Frame f;
  f.x = nice_axis(xr.lo, xr.hi, 5, plot.x_counts ? 1.0 : 0.0);
  f.y = nice_axis(yr.lo, yr.hi);
  f.left = kPlotLeftPx;
  f.right = kPlotWidthPx - kPlotRightPx;
  f.top = kPlotTopPx;
  f.bottom = kPlotHeightPx - kPlotBottomPx;
  const std::size_t legend_rows = (plot.series.size() + kLegendColumns - 1) / kLegendColumns;
  const double height = kPlotHeightPx + static_cast<double>(legend_rows) * kLegendRowPx +
                        (legend_rows > 0 ? 6.0 : 0.0);

  std::string out = svg_open(kPlotWidthPx, height, plot.title);
  out += x_axis(f, plot.x_label, kPlotHeightPx - 10);
  for (const double t : f.y.ticks) {
    const double y = f.py(t);
    out += line(f.left, y, f.right, y, "class=\"grid\" stroke=\"#e0e0e0\"");
    out += text(f.left - 6, y + 4, "end", "tick", tick_label(t, f.y.step));
  }
  if (!plot.y_label.empty()) {
    const double x = 16, y = (f.top + f.bottom) / 2;
    out += text(x, y, "middle", "axis-label", plot.y_label,
                " transform=\"rotate(-90 " + svg_number(x) + " " + svg_number(y) + ")\"");
  }
  out += "<rect class=\"plot-area\" x=\"" + svg_number(f.left) + "\" y=\"" + svg_number(f.top) +
         "\" width=\"" + svg_number(f.right - f.left) + "\" height=\"" +
         svg_number(f.bottom - f.top) + "\" fill=\"none\" stroke=\"#999999\"/>\n";
  // Every band under every line, so that no band hides another series' line.
  for (std::size_t i = 0; i < plot.series.size(); ++i)
    if (has_band(plot.series[i])) out += band_polygon(f, plot.series[i], i);
  for (std::size_t i = 0; i < plot.series.size(); ++i) out += series_line(f, plot.series[i], i);

  const double column = (f.right - f.left) / kLegendColumns;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const double x = f.left + static_cast<double>(i % kLegendColumns) * column;
    const double y =
        kPlotHeightPx + static_cast<double>(i / kLegendColumns) * kLegendRowPx + kLegendRowPx / 2;
    out += line(x, y, x + 20, y,
                "class=\"legend\" stroke=\"" + std::string(colour(i)) + "\" stroke-width=\"3\"");
    out += text(x + 26, y + 4, "start", "legend", plot.series[i].name);
  }
  out += "</svg>\n";
  return out;
}

std::string forest_plot_svg(const ForestPlot& plot) {
  double m = 0.0;
  bool any = false;
  for (const ForestRow& r : plot.rows) {
    if (!finite(r.estimate)) continue;
    any = true;
    m = std::max(m, std::fabs(r.estimate));
    if (finite(r.low) && finite(r.high)) m = std::max({m, std::fabs(r.low), std::fabs(r.high)});
  }
  if (!any) return no_data_svg(plot.title);
  if (m == 0.0) m = 1.0;

  Frame f;
  f.x = nice_axis(-m, m);  // symmetric: floor(-m / step) = -ceil(m / step)
  f.left = kForestLeftPx;
  f.right = kPlotWidthPx - kPlotRightPx;
  f.top = kPlotTopPx;
  f.bottom = kPlotTopPx + static_cast<double>(plot.rows.size()) * kForestRowPx;
  const double height = f.bottom + 44;

  std::string out = svg_open(kPlotWidthPx, height, plot.title);
  out += x_axis(f, plot.x_label, height - 8);
  out += "<rect class=\"plot-area\" x=\"" + svg_number(f.left) + "\" y=\"" + svg_number(f.top) +
         "\" width=\"" + svg_number(f.right - f.left) + "\" height=\"" +
         svg_number(f.bottom - f.top) + "\" fill=\"none\" stroke=\"#999999\"/>\n";
  const double zero = f.px(0.0);
  out += line(zero, f.top, zero, f.bottom,
              "class=\"zero\" stroke=\"#000000\" stroke-dasharray=\"4 3\"");
  for (std::size_t i = 0; i < plot.rows.size(); ++i) {
    const ForestRow& r = plot.rows[i];
    const double y = f.top + (static_cast<double>(i) + 0.5) * kForestRowPx;
    out += text(f.left - 8, y + 4, "end", "row-label", r.label);
    if (!finite(r.estimate)) {
      out += text(f.left + 8, y + 4, "start", "no-data", "no data", " fill=\"#666666\"");
      continue;
    }
    if (finite(r.low) && finite(r.high)) {
      const double x1 = f.px(std::min(r.low, r.high)), x2 = f.px(std::max(r.low, r.high));
      out += line(x1, y, x2, y, "class=\"interval\" stroke=\"#1f77b4\" stroke-width=\"2\"");
      out += line(x1, y - 5, x1, y + 5, "class=\"whisker\" stroke=\"#1f77b4\" stroke-width=\"2\"");
      out += line(x2, y - 5, x2, y + 5, "class=\"whisker\" stroke=\"#1f77b4\" stroke-width=\"2\"");
    }
    out += "<circle class=\"estimate\" cx=\"" + svg_number(f.px(r.estimate)) + "\" cy=\"" +
           svg_number(y) + "\" r=\"4\" fill=\"#d62728\"/>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace arena

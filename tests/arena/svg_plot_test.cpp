// Tests for the inline-SVG plots of the HTML reports (arena/report/svg_plot.cpp): round tick
// values, data mapped to the right pixels (read back from the SVG's own coordinates), bands that
// enclose their lines, the forest plot's zero line and intervals, NaN and infinite points left
// out, and a "no data" figure for nothing to draw.
#include "arena/report/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace arena {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The value of attribute `name` of the first element whose text starts with `start`.
std::string attribute(const std::string& svg, const std::string& start, const std::string& name) {
  const std::size_t at = svg.find(start);
  if (at == std::string::npos) return "";
  const std::size_t end = svg.find('>', at);
  const std::string element = svg.substr(at, end - at);
  const std::size_t key = element.find(" " + name + "=\"");
  if (key == std::string::npos) return "";
  const std::size_t from = key + name.size() + 3;
  return element.substr(from, element.find('"', from) - from);
}

std::vector<PlotPoint> points_of(const std::string& text) {
  std::vector<PlotPoint> out;
  std::istringstream in(text);
  std::string pair;
  while (in >> pair) {
    const std::size_t comma = pair.find(',');
    out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
  }
  return out;
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(NiceAxisTest, TicksAtOneTwoOrFiveTimesAPowerOfTen) {
  const PlotAxis a = nice_axis(0.3, 9.7);  // 9.4 / 5 = 1.88: step 2
  EXPECT_DOUBLE_EQ(a.step, 2.0);
  EXPECT_EQ(a.ticks, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const PlotAxis b = nice_axis(0.0, 1.0);  // 0.2 exactly: step 0.2, not 0.5
  ASSERT_EQ(b.ticks.size(), 6u);
  EXPECT_NEAR(b.ticks[3], 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(b.max, 1.0);
  const PlotAxis c = nice_axis(-0.37, 0.12);  // 0.098: step 0.1, rounded out to [-0.4, 0.2]
  EXPECT_NEAR(c.step, 0.1, 1e-12);
  EXPECT_NEAR(c.min, -0.4, 1e-12);
  EXPECT_NEAR(c.max, 0.2, 1e-12);
  EXPECT_EQ(c.ticks.size(), 7u);
  EXPECT_EQ(c.ticks[4], 0.0);              // exactly zero, so it prints "0"
  const PlotAxis d = nice_axis(3.0, 3.0);  // widened by 10 %: [2.7, 3.3], step 0.2
  EXPECT_NEAR(d.min, 2.6, 1e-12);
  EXPECT_NEAR(d.max, 3.4, 1e-12);
}

TEST(SvgNumberTest, TwoDecimalsAtMostAndNoNegativeZero) {
  EXPECT_EQ(svg_number(344.0), "344");
  EXPECT_EQ(svg_number(12.5), "12.5");
  EXPECT_EQ(svg_number(-3.254), "-3.25");
  EXPECT_EQ(svg_number(-0.001), "0");
  EXPECT_EQ(svg_number(kNaN), "0");
}

TEST(LinePlotTest, PointsMapToThePlotAreaBetweenTheOuterTicks) {
  LinePlot plot;
  plot.title = "t";
  plot.series = {{"a", {{0, 0}, {5, 0.5}, {10, 1}}, {}, {}}};
  const std::string svg = line_plot_svg(plot);
  // x axis 0..10 over 64..624 px, y axis 0..1 over 272..32 px (plot area 560 x 240).
  const std::vector<PlotPoint> p =
      points_of(attribute(svg, "<polyline class=\"series\" data-series=\"a\"", "points"));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_DOUBLE_EQ(p[0].x, 64);
  EXPECT_DOUBLE_EQ(p[0].y, 272);
  EXPECT_DOUBLE_EQ(p[1].x, 344);
  EXPECT_DOUBLE_EQ(p[1].y, 152);
  EXPECT_DOUBLE_EQ(p[2].x, 624);
  EXPECT_DOUBLE_EQ(p[2].y, 32);
  EXPECT_EQ(attribute(svg, "<rect class=\"plot-area\"", "width"), "560");
  // Tick labels with the decimals of the step.
  EXPECT_NE(svg.find(">0.6</text>"), std::string::npos);
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
}

TEST(LinePlotTest, CountsOnTheXAxisTickAtWholeNumbersOnly) {
  LinePlot plot;
  plot.x_counts = true;
  plot.series = {{"a", {{1, 0}, {2, 1}}, {}, {}}};
  const std::string svg = line_plot_svg(plot);
  // Without x_counts the ticks would be 1, 1.2, ..., 2; with it 1 and 2 at the plot's edges.
  EXPECT_EQ(svg.find(">1.2</text>"), std::string::npos);
  const std::vector<PlotPoint> p =
      points_of(attribute(svg, "<polyline class=\"series\" data-series=\"a\"", "points"));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].x, 64);
  EXPECT_DOUBLE_EQ(p[1].x, 624);
  EXPECT_EQ(nice_axis(0, 3, 5, 1.0).ticks, (std::vector<double>{0, 1, 2, 3}));
  plot.x_counts = false;
  EXPECT_NE(line_plot_svg(plot).find(">1.2</text>"), std::string::npos);
}

TEST(LinePlotTest, ABandPolygonEnclosesItsLine) {
  LinePlot plot;
  plot.series = {{"regret", {{1, 0.5}, {2, 1.0}, {3, 2.0}}, {0.2, 0.4, 1.0}, {0.8, 1.7, 3.0}}};
  const std::string svg = line_plot_svg(plot);
  const std::vector<PlotPoint> line =
      points_of(attribute(svg, "<polyline class=\"series\" data-series=\"regret\"", "points"));
  const std::vector<PlotPoint> band =
      points_of(attribute(svg, "<polygon class=\"band\" data-series=\"regret\"", "points"));
  ASSERT_EQ(line.size(), 3u);
  ASSERT_EQ(band.size(), 6u);  // the high edge left to right, then the low edge back
  for (std::size_t i = 0; i < line.size(); ++i) {
    const PlotPoint& high = band[i];
    const PlotPoint& low = band[band.size() - 1 - i];
    EXPECT_DOUBLE_EQ(high.x, line[i].x);
    EXPECT_DOUBLE_EQ(low.x, line[i].x);
    // Pixel y grows downwards: the high edge is above the line, the low edge below.
    EXPECT_LT(high.y, line[i].y);
    EXPECT_GT(low.y, line[i].y);
  }
}

TEST(LinePlotTest, NanAndInfinitePointsAreLeftOut) {
  LinePlot plot;
  plot.series = {{"a", {{0, 0}, {kNaN, 1}, {1, kInf}, {2, 2}}, {}, {}}};
  const std::string svg = line_plot_svg(plot);
  const std::vector<PlotPoint> p =
      points_of(attribute(svg, "<polyline class=\"series\" data-series=\"a\"", "points"));
  ASSERT_EQ(p.size(), 2u);
  // The axes come from the finite points only: x 0..2, y 0..2 fill the plot area.
  EXPECT_DOUBLE_EQ(p[0].x, 64);
  EXPECT_DOUBLE_EQ(p[1].x, 624);
  EXPECT_DOUBLE_EQ(p[1].y, 32);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(LinePlotTest, NothingToDrawIsANoDataFigure) {
  LinePlot empty;
  empty.title = "weights";
  const std::string a = line_plot_svg(empty);
  EXPECT_NE(a.find(">no data</text>"), std::string::npos);
  EXPECT_EQ(a.rfind("<svg", 0), 0u);
  EXPECT_EQ(a.find("polyline"), std::string::npos);
  LinePlot only_nan;
  only_nan.series = {{"a", {{kNaN, kNaN}, {1, kNaN}}, {}, {}}};
  EXPECT_NE(line_plot_svg(only_nan).find(">no data</text>"), std::string::npos);
}

TEST(LinePlotTest, LegendNamesAreEscapedAndTheLegendGrowsThePicture) {
  LinePlot plot;
  plot.series = {{"<b>&", {{0, 0}, {1, 1}}, {}, {}},
                 {"b", {{0, 1}, {1, 0}}, {}, {}},
                 {"c", {{0, 2}, {1, 0}}, {}, {}}};
  const std::string svg = line_plot_svg(plot);
  EXPECT_NE(svg.find(">&lt;b&gt;&amp;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("<b>&"), std::string::npos);
  // Three series: two legend rows of 18 px below the 320 px plot, plus 6 px.
  EXPECT_EQ(attribute(svg, "<svg", "height"), "362");
  EXPECT_EQ(count(svg, "<polyline class=\"series\""), 3);
  EXPECT_EQ(svg, line_plot_svg(plot));
}

TEST(ForestPlotTest, ZeroIsInTheMiddleAndIntervalsSitAtTheirValues) {
  ForestPlot plot;
  plot.rows = {{"vs wall", 0.5, -1.0, 2.0}, {"overall", -0.25, -0.5, 0.0}};
  const std::string svg = forest_plot_svg(plot);
  // |values| up to 2: the axis runs -2..2 over 176..624 px, so x = 176 + (v + 2) * 112.
  EXPECT_EQ(attribute(svg, "<line class=\"zero\"", "x1"), "400");
  EXPECT_EQ(attribute(svg, "<line class=\"interval\"", "x1"), "288");
  EXPECT_EQ(attribute(svg, "<line class=\"interval\"", "x2"), "624");
  EXPECT_EQ(attribute(svg, "<circle class=\"estimate\"", "cx"), "456");
  // The first row's centre is half a row below the top.
  EXPECT_EQ(attribute(svg, "<circle class=\"estimate\"", "cy"), "45");
  EXPECT_EQ(count(svg, "<circle class=\"estimate\""), 2);
  EXPECT_NE(svg.find(">vs wall</text>"), std::string::npos);
}

TEST(ForestPlotTest, ARowWithoutAnEstimateSaysSoAndNoRowsIsNoData) {
  ForestPlot plot;
  plot.rows = {{"vs press", kNaN, kNaN, kNaN}, {"overall", 1.0, kNaN, 3.0}};
  const std::string svg = forest_plot_svg(plot);
  EXPECT_EQ(count(svg, "<circle class=\"estimate\""), 1);
  EXPECT_EQ(count(svg, "<line class=\"interval\""), 0);  // an interval needs both ends
  EXPECT_NE(svg.find(">no data</text>"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  // Estimate 1 alone sets the scale: -1..1, so 1 is at the right edge.
  EXPECT_EQ(attribute(svg, "<circle class=\"estimate\"", "cx"), "624");
  EXPECT_NE(forest_plot_svg({}).find(">no data</text>"), std::string::npos);
}

}  // namespace
}  // namespace arena

// The HTML report of a parameter sweep; see sweep_html_report.h.
#include "arena/report/sweep_html_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "arena/io/json_reader.h"
#include "arena/report/html_document.h"
#include "arena/report/svg_plot.h"

namespace arena {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string values_text(const SweepReport& r, const std::vector<double>& values, std::size_t skip) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i == skip) continue;
    out += (out.empty() ? "" : ", ") + r.keys[i] + " = " + format_number(values[i]);
  }
  return out;
}

std::string ranking_table(const SweepReport& r) {
  HtmlTable t;
  t.caption =
      "Candidates ranked by the paired mean goal difference, candidate minus the unchanged "
      "config, over all opponents";
  t.header = {"rank", "candidate"};
  for (const std::string& k : r.keys) t.header.push_back(k);
  for (const char* h : {"pairs", "cand \u2212 base", "95% CI", "Wilcoxon p", "Holm p", "verdict"})
    t.header.push_back(h);
  t.header_kinds.assign(t.header.size(), CellKind::kNumber);
  t.header_kinds[1] = CellKind::kText;
  t.header_kinds.back() = CellKind::kText;
  for (std::size_t rank = 0; rank < r.ranking.size(); ++rank) {
    const SweepResult& c = r.candidates[r.ranking[rank]];
    const PairedComparison& p = c.paired.paired;
    std::vector<HtmlCell> row = {number_cell(std::to_string(rank + 1)), r.best == r.ranking[rank]
                                                                            ? heading_cell(c.name)
                                                                            : text_cell(c.name)};
    for (double v : c.values) row.push_back(number_cell(format_number(v)));
    std::optional<std::pair<double, double>> ci;
    if (p.difference_ci) ci = std::pair{p.difference_ci->low, p.difference_ci->high};
    row.push_back(number_cell(std::to_string(p.pairs)));
    row.push_back(number_cell(fixed_text(p.mean_difference, 2)));
    row.push_back(number_cell(interval_text(ci, 2)));
    row.push_back(number_cell(fixed_text(p.wilcoxon.p_value, 4)));
    row.push_back(number_cell(fixed_text(c.p_holm, 4)));
    row.push_back(text_cell(c.verdict == Verdict::kBBetter   ? "better"
                            : c.verdict == Verdict::kABetter ? "worse"
                                                             : "no significant difference"));
    t.rows.push_back(std::move(row));
  }
  return html_table(t);
}

std::string forest(const SweepReport& r) {
  ForestPlot plot;
  plot.title = "Candidate \u2212 base: mean goal difference per match, paired, 95% interval";
  plot.x_label = "goal difference of the candidate minus the unchanged config's";
  for (std::size_t k : r.ranking) {
    const PairedComparison& p = r.candidates[k].paired.paired;
    plot.rows.push_back({r.candidates[k].name, p.mean_difference.value_or(kNaN),
                         p.difference_ci ? p.difference_ci->low : kNaN,
                         p.difference_ci ? p.difference_ci->high : kNaN});
  }
  return html_figure(forest_plot_svg(plot),
                     "Intervals are the bootstrap's, not corrected for the number of candidates; "
                     "the verdicts in the table are (Holm).");
}

std::string quality_tables(const SweepReport& r) {
  std::string out;
  for (const QualityRanking& q : r.quality_rankings) {
    HtmlTable t;
    t.caption = q.figure + (q.lower_is_better ? " (lower is better)" : " (higher is better)");
    t.header = {"rank", "team", "value [95% CI]", "n"};
    t.header_kinds = {CellKind::kNumber, CellKind::kText, CellKind::kNumber, CellKind::kNumber};
    for (std::size_t i = 0; i < q.order.size(); ++i) {
      const auto& [team, f] = q.order[i];
      t.rows.push_back({number_cell(std::to_string(i + 1)),
                        team == kSweepBase ? heading_cell(team) : text_cell(team),
                        number_cell(quality_value_text(f)), number_cell(std::to_string(f.n))});
    }
    out += html_table(t);
  }
  return out;
}

}  // namespace

std::string response_curve_svg(const SweepReport& r, std::size_t axis) {
  LinePlot plot;
  plot.title = "Response to " + r.keys[axis];
  plot.x_label = r.keys[axis];
  plot.y_label = "candidate \u2212 base (goals)";
  struct Point {
    double x, y, low, high;
  };
  // One line per combination of the other axes' values, the points in the order of this one's;
  // the line through the base's values of the others passes through the base itself, at 0.
  std::map<std::string, std::vector<Point>> lines;
  const auto point = [axis](const SweepResult& c) {
    const PairedComparison& p = c.paired.paired;
    return Point{c.values[axis], p.mean_difference.value_or(kNaN),
                 p.difference_ci ? p.difference_ci->low : kNaN,
                 p.difference_ci ? p.difference_ci->high : kNaN};
  };
  for (const SweepResult& c : r.candidates)
    lines[values_text(r, c.values, axis)].push_back(point(c));
  if (lines.size() > 8) {  // random designs: every point its own combination
    std::vector<Point> all;
    for (const SweepResult& c : r.candidates) all.push_back(point(c));
    lines = {{"", all}};
  }
  if (const auto base = lines.find(values_text(r, r.base_values, axis)); base != lines.end())
    base->second.push_back({r.base_values[axis], 0.0, 0.0, 0.0});
  double lo = r.base_values[axis], hi = r.base_values[axis];
  for (auto& [name, points] : lines) {
    std::stable_sort(points.begin(), points.end(),
                     [](const Point& a, const Point& b) { return a.x < b.x; });
    PlotSeries s;
    s.name = name.empty() ? "paired difference" : name;
    for (const Point& p : points) {
      s.points.push_back({p.x, p.y});
      s.low.push_back(p.low);
      s.high.push_back(p.high);
      lo = std::min(lo, p.x);
      hi = std::max(hi, p.x);
    }
    plot.series.push_back(std::move(s));
  }
  plot.series.push_back(
      {"zero: the unchanged config (its value " + format_number(r.base_values[axis]) + ")",
       {{lo, 0.0}, {hi, 0.0}},
       {},
       {}});
  return line_plot_svg(plot);
}

std::string sweep_html(const SweepHtmlInput& in, const SweepReport& r) {
  HtmlPage page;
  page.title = in.title;
  page.command = in.command;
  page.facts = {{"design", in.design},
                {"candidates", std::to_string(r.candidates.size())},
                {"opponents", std::to_string(in.opponents)},
                {"seeds", std::to_string(in.seeds)},
                {"matches", std::to_string(r.matches)},
                {"best", r.best ? r.candidates[*r.best].name : std::string(kSweepBase)},
                {"spec digest", in.digest}};
  page.contents = {{"ranking", "Ranking by goal difference"},
                   {"response", "Response curves"},
                   {"quality", "Game quality"}};
  std::string curves;
  for (std::size_t a = 0; a < r.keys.size(); ++a)
    curves += html_figure(response_curve_svg(r, a),
                          "The paired mean difference of each candidate against its value of " +
                              r.keys[a] + ", with the 95% interval as a band.");
  page.body =
      html_section("ranking", "Ranking by goal difference",
                   html_paragraph("Each candidate played every opponent on the same seeds and "
                                  "colours as the unchanged config (the base); verdicts are "
                                  "decided on Wilcoxon's signed-rank p after Holm's correction "
                                  "over the " +
                                  std::to_string(r.candidates.size()) + " candidates.") +
                       ranking_table(r) + forest(r)) +
      html_section("response", "Response curves", curves) +
      html_section("quality", "Game quality", quality_tables(r));
  return html_page(page);
}

}  // namespace arena

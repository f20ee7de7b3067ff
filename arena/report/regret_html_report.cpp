// The HTML report of the adaptation regret (regret_html_report.h).
#include "arena/report/regret_html_report.h"

#include <cmath>

#include "arena/report/html_document.h"
#include "arena/report/html_report_tables.h"
#include "arena/report/svg_plot.h"

namespace arena {

namespace {

std::string join(const std::vector<std::string>& parts, const std::string& by = ", ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : by) + p;
  return out;
}

std::string interval(const std::optional<Interval>& i, int digits) {
  return interval_text(i ? std::optional(std::pair{i->low, i->high}) : std::nullopt, digits);
}

std::string rate(const RunRate& r, int digits) {
  if (r.runs == 0) return "\u2013";
  return fixed_text(r.mean, digits) + (r.ci ? " " + interval(r.ci, digits) : "");
}

// One verdict as a table row: the question's answer with its test and numbers.
std::vector<HtmlCell> verdict_row(const std::string& what, const TestVerdict& v) {
  if (!v.tested) {
    return {text_cell(what),        text_cell(v.verdict),  text_cell(v.test),
            text_cell("\u2013"),    number_cell("\u2013"), number_cell("\u2013"),
            text_cell("not tested")};
  }
  return {text_cell(what),
          text_cell(v.verdict),
          text_cell(v.test),
          text_cell(v.statistic_name + " = " +
                    (std::isfinite(v.statistic) ? fixed_text(v.statistic, 3) : "inf")),
          number_cell(p_text(v.p)),
          number_cell(std::to_string(v.n) + " " + v.n_unit),
          text_cell(v.significant ? "yes" : "no")};
}

HtmlTable verdict_table(const std::string& caption) {
  HtmlTable t;
  t.caption = caption;
  t.header = {"question", "verdict", "test", "statistic", "p", "n", "significant at 5%"};
  t.header_kinds = {CellKind::kText,   CellKind::kText,   CellKind::kText, CellKind::kText,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kText};
  return t;
}

std::string baselines_table(const OpponentRegret& r) {
  if (r.baselines.empty()) return html_paragraph("No fixed-play baselines.");
  HtmlTable t;
  t.caption = "Fixed offensive plays against " + r.opponent +
              ", best first: mean reward per selection (measured only where the play applies) "
              "with its 95% bootstrap interval";
  t.header = {"Play", "selections", "mean reward", "95% CI"};
  t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (const PlayBaseline& b : r.baselines) {
    t.rows.push_back({text_cell(b.play), number_cell(std::to_string(b.selections)),
                      number_cell(fixed_text(b.mean_reward, 3)), number_cell(interval(b.ci, 3))});
  }
  return html_table(t);
}

std::string rules_table(const OpponentRegret& r) {
  HtmlTable t;
  t.caption = "Rules against " + r.opponent +
              " by rates (mean over the runs with its 95% interval): never after different "
              "numbers of selections";
  t.header = {"rule",
              "selections / match",
              "reward / selection",
              "reward / minute",
              "goal diff. / match",
              "regret / selection",
              "realised regret / selection"};
  t.header_kinds = {CellKind::kText,   CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (const RuleResult& rule : r.rules) {
    t.rows.push_back({text_cell(rule.rule), number_cell(rate(rule.selections, 1)),
                      number_cell(rate(rule.reward_per_selection, 3)),
                      number_cell(rate(rule.reward_per_minute, 3)),
                      number_cell(rate(rule.goal_difference, 2)),
                      number_cell(rate(rule.regret_per_selection, 3)),
                      number_cell(rate(rule.realised_regret_per_selection, 3))});
  }
  t.rows.push_back({heading_cell("oracle"), number_cell("\u2013"),
                    number_cell(fixed_text(r.oracle.reward_per_selection, 3)),
                    number_cell(rate(r.oracle.reward_per_minute, 3)), number_cell("\u2013"),
                    number_cell("0"), number_cell("\u2013")});
  return html_table(t) +
         html_paragraph(
             "Regret per selection is the contextual pseudo-regret: at each "
             "offensive selection, the best baseline value among the plays that "
             "applied minus the chosen play's baseline value (docs/regret.md). The "
             "oracle plays the best fixed play of each applicability context at every "
             "selection the adaptive teams made.");
}

std::string contexts_table(const OpponentRegret& r) {
  if (r.oracle.contexts.empty()) return "";
  HtmlTable t;
  t.caption = "Applicability contexts met against " + r.opponent +
              " (the offensive plays that applied at a selection), most frequent first, with the "
              "oracle's play";
  t.header = {"plays that applied", "selections", "oracle's play", "its value"};
  t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kText, CellKind::kNumber};
  for (const ApplicabilityContext& c : r.oracle.contexts) {
    t.rows.push_back({text_cell(join(c.plays)), number_cell(std::to_string(c.selections)),
                      text_cell(c.best), number_cell(fixed_text(c.value, 3))});
  }
  return html_table(t);
}

std::string opponent_verdicts(const OpponentRegret& r) {
  HtmlTable t = verdict_table("Verdicts against " + r.opponent);
  t.rows.push_back(
      verdict_row("Is a fixed play better than the median play?", r.median_test.verdict));
  for (const RuleResult& rule : r.rules)
    for (const VersusNone& v : rule.versus_none)
      t.rows.push_back(
          verdict_row("Does " + rule.rule + " beat none on " + v.metric + "?", v.verdict));
  return html_table(t);
}

std::string regret_plot(const OpponentRegret& r) {
  LinePlot plot;
  plot.title = "Contextual regret, vs " + r.opponent;
  plot.x_label = "offensive selections";
  plot.y_label = "regret (reward)";
  plot.x_counts = true;
  for (const RuleResult& rule : r.rules) {
    PlotSeries s;
    s.name = rule.rule + " (" + std::to_string(rule.regret.runs) + " runs)";
    for (std::size_t k = 0; k < rule.regret.mean.size(); ++k)
      s.points.push_back({static_cast<double>(k + 1), rule.regret.mean[k]});
    s.low = rule.regret.low;
    s.high = rule.regret.high;
    plot.series.push_back(std::move(s));
  }
  return html_figure(line_plot_svg(plot),
                     "Mean contextual pseudo-regret over the runs after k offensive selections, up "
                     "to the shortest run: the sum over selections of the best baseline value "
                     "among the plays that applied minus the chosen play's; the band is the 95% "
                     "normal interval of the mean. Compare rules by the rates in the table, not "
                     "by where the curves end.");
}

std::string weights_plot(const OpponentRegret& r, const RuleResult& rule) {
  LinePlot plot;
  plot.title = "Offensive play weights under " + rule.rule + ", vs " + r.opponent;
  plot.x_label = "match time (s)";
  plot.y_label = "weight";
  for (const WeightTrajectory& t : rule.weights) {
    PlotSeries s;
    s.name = t.play;
    for (std::size_t k = 0; k < t.mean.size() && k < r.times_s.size(); ++k)
      s.points.push_back({r.times_s[k], t.mean[k]});
    s.low = t.low;
    s.high = t.high;
    plot.series.push_back(std::move(s));
  }
  return html_figure(line_plot_svg(plot),
                     "Each offensive play's weight against match time: the mean over the runs, "
                     "with a band from the 10th to the 90th percentile of the runs.");
}

std::string rule_part(const OpponentRegret& r, const RuleResult& rule) {
  std::string out;
  if (rule.skipped > 0)
    out += html_paragraph(std::to_string(rule.skipped) +
                          " offensive selections had no comparator (no play that applied has a "
                          "baseline value) and are left out of the regret.");
  out += weights_plot(r, rule);
  out +=
      usage_table_html(rule.half_time,
                       "Offensive weights at the end of the first half "
                       "against " +
                           r.opponent + " (" + rule.rule + ", mean over runs; as Tables 9 and 10)");
  out += usage_table_html(rule.end, "Offensive weights at the end of the match against " +
                                        r.opponent + " (" + rule.rule + ", mean over runs)");
  return out;
}

std::string between_section(const RegretReport& report) {
  HtmlTable t = verdict_table("Verdicts between the opponents");
  t.rows.push_back(
      verdict_row("Is the best play different between the opponents?", report.best_play.verdict));
  for (const RuleRanking& k : report.rankings)
    t.rows.push_back(verdict_row("Under " + k.rule +
                                     ", do the final weights rank the plays differently beyond "
                                     "what the selection counts explain (Tables 9 and 10)?",
                                 k.test.verdict));
  for (const RuleRanking& k : report.rankings)
    if (k.own_results.verdict.tested)
      t.rows.push_back(verdict_row("The same under " + k.rule +
                                       ", the null's results drawn from the rule's own runs "
                                       "(a check)",
                                   k.own_results.verdict));
  std::string out = html_table(t);
  if (!report.best_play.plays.empty())
    out += html_paragraph("Plays in the permutation test (selected against every opponent): " +
                          join(report.best_play.plays) +
                          "; best on the pooled baselines: " + report.best_play.pooled_best + ".");
  out += html_paragraph(
      "Every verdict is decided at alpha = 0.05 on the p-value shown, after the correction the "
      "test names; a verdict without a test is not given.");
  return out;
}

}  // namespace

std::string regret_html(const TournamentHtmlInput& in, const RegretReport& report) {
  HtmlSections s;
  for (std::size_t i = 0; i < report.opponents.size(); ++i) {
    const OpponentRegret& r = report.opponents[i];
    std::string content = baselines_table(r) + rules_table(r) + opponent_verdicts(r) +
                          regret_plot(r) + contexts_table(r);
    for (const RuleResult& rule : r.rules)
      content += html_subsection("Rule " + rule.rule, rule_part(r, rule));
    s.add("opponent-" + std::to_string(i + 1), "Against " + r.opponent, content);
  }
  s.add("between", "Between the opponents", between_section(report));
  add_quality_section(in, s);
  add_match_rows_section(in, s);
  return batch_page(in, s);
}

}  // namespace arena

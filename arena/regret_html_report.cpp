// The HTML report of the adaptation regret (regret_html_report.h).
#include "arena/regret_html_report.h"

#include "arena/html_document.h"
#include "arena/html_report_tables.h"
#include "arena/svg_plot.h"

namespace arena {

namespace {

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
  return out;
}

std::string baselines_table(const OpponentRegret& r) {
  if (r.baselines.empty()) return html_paragraph("No fixed-play baselines.");
  HtmlTable t;
  t.caption = "Fixed offensive plays against " + r.opponent +
              ", best first: mean reward per selection with its 95% bootstrap interval";
  t.header = {"Play", "selections", "mean reward", "95% CI"};
  t.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (const PlayBaseline& b : r.baselines) {
    t.rows.push_back(
        {text_cell(b.play), number_cell(std::to_string(b.selections)),
         number_cell(fixed_text(b.mean_reward, 3)),
         number_cell(interval_text(
             b.ci ? std::optional(std::pair{b.ci->low, b.ci->high}) : std::nullopt, 3))});
  }
  return html_table(t);
}

std::string regret_plot(const OpponentRegret& r) {
  LinePlot plot;
  plot.title = "Regret against the best fixed play, vs " + r.opponent;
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
                     "Mean pseudo-regret over the runs after k offensive selections: k times the "
                     "best fixed play's mean reward minus the reward collected; the band is the "
                     "95% normal interval of the mean.");
}

std::string weights_plot(const OpponentRegret& r, const RuleResult& rule) {
  LinePlot plot;
  plot.title = "Offensive play weights under " + rule.rule + ", vs " + r.opponent;
  plot.x_label = "offensive selections";
  plot.y_label = "weight";
  plot.x_counts = true;
  for (const WeightTrajectory& t : rule.weights) {
    PlotSeries s;
    s.name = t.play;
    for (std::size_t k = 0; k < t.mean.size(); ++k)
      s.points.push_back({static_cast<double>(k), t.mean[k]});
    plot.series.push_back(std::move(s));
  }
  return html_figure(line_plot_svg(plot),
                     "Each offensive play's weight after the adaptive team's k-th offensive "
                     "selection (0: the playbook's weight), mean over the runs.");
}

std::string rule_part(const OpponentRegret& r, const RuleResult& rule) {
  std::string out = html_paragraph(
      "Mean reward " + fixed_text(rule.mean_reward, 3) + " per offensive selection; regret after " +
      std::to_string(rule.regret.mean.size()) + " selections " +
      (rule.regret.mean.empty()
           ? std::string("\u2013")
           : fixed_text(rule.regret.mean.back(), 2) + " " +
                 interval_text(std::pair{rule.regret.low.back(), rule.regret.high.back()}, 2)) +
      " over " + std::to_string(rule.regret.runs) + " runs.");
  out += weights_plot(r, rule);
  out +=
      usage_table_html(rule.half_time,
                       "Offensive weights at the end of the first half "
                       "against " +
                           r.opponent + " (" + rule.rule + ", mean over runs; as Tables 9 and 10)");
  out += usage_table_html(rule.end, "Offensive weights at the end of the match against " +
                                        r.opponent + " (" + rule.rule + ", mean over runs)");
  out += html_paragraph("Ranking by final weight: " + join(rule.ranking) + ".");
  return out;
}

std::string ranking_section(const std::vector<OpponentRegret>& report) {
  if (report.size() < 2)
    return html_paragraph("One opponent: nothing to compare the ranking of the plays with.");
  HtmlTable t;
  t.caption = "Offensive plays by final weight, best first, per rule and opponent";
  t.header = {"rule", "opponent", "ranking", "same as the first opponent"};
  std::string summary;
  for (std::size_t i = 0; i < report.front().rules.size(); ++i) {
    const RuleResult& first = report.front().rules[i];
    bool same = true;
    for (const OpponentRegret& o : report) {
      if (i >= o.rules.size()) continue;
      const bool equal = o.rules[i].ranking == first.ranking;
      same = same && equal;
      t.rows.push_back({text_cell(first.rule), text_cell(o.opponent),
                        text_cell(join(o.rules[i].ranking)), text_cell(equal ? "yes" : "no")});
    }
    summary += html_paragraph(
        "Under " + first.rule + " the ranking of the plays " +
        (same ? "is the same against every opponent." : "differs between the opponents."));
  }
  return summary + html_table(t);
}

}  // namespace

std::string regret_html(const TournamentHtmlInput& in, const std::vector<OpponentRegret>& report) {
  HtmlSections s;
  for (std::size_t i = 0; i < report.size(); ++i) {
    const OpponentRegret& r = report[i];
    std::string content = baselines_table(r) + regret_plot(r);
    for (const RuleResult& rule : r.rules)
      content += html_subsection("Rule " + rule.rule, rule_part(r, rule));
    s.add("opponent-" + std::to_string(i + 1), "Against " + r.opponent, content);
  }
  s.add("ranking", "Ranking of the plays", ranking_section(report));
  add_quality_section(in, s);
  add_match_rows_section(in, s);
  return batch_page(in, s);
}

}  // namespace arena

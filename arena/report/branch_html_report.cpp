// The page of `arena branch`; see branch_html_report.h.
#include "arena/report/branch_html_report.h"

#include <cstdio>

#include "arena/report/html_document.h"

namespace arena {

namespace {

using sim::wire::TeamColour;

std::string colour_name(TeamColour t) {
  return std::string(sim::wire::to_string(t));
}

std::vector<HtmlCell> proportion_row(const std::string& what, const Proportion& p) {
  const double share = p.n > 0 ? static_cast<double>(p.count) / static_cast<double>(p.n) : 0.0;
  std::optional<std::pair<double, double>> ci;
  if (p.ci95) ci = std::pair{p.ci95->low, p.ci95->high};
  return {text_cell(what), number_cell(std::to_string(p.count) + "/" + std::to_string(p.n)),
          number_cell(percent_text(share, 0)), number_cell(interval_text(ci, 2))};
}

std::string outcomes_html(const std::vector<BranchRun>& runs) {
  const BranchOutcomes o = outcomes_of(runs);
  HtmlTable table;
  table.header = {"outcome", "seeds", "share", "95 % interval (Wilson)"};
  table.header_kinds = {CellKind::kText, CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (TeamColour t : sim::wire::kBothTeams)
    table.rows.push_back(proportion_row(colour_name(t) + " scored", o.scored[sim::wire::index(t)]));
  for (int p = 0; p < 4; ++p)
    table.rows.push_back(
        proportion_row(std::string("ball at the end: ") + to_string(static_cast<EndPossession>(p)),
                       o.possession[p]));
  for (TeamColour t : sim::wire::kBothTeams) {
    for (const auto& [name, p] : o.plays[sim::wire::index(t)])
      table.rows.push_back(proportion_row(colour_name(t) + " ran " + name, p));
  }
  return html_table(table);
}

std::string runs_html(const std::vector<BranchRun>& runs) {
  HtmlTable table;
  table.header = {"seed",         "yellow goals", "blue goals", "ball at the end",
                  "yellow plays", "blue plays",   "log digest"};
  for (const BranchRun& r : runs) {
    std::array<std::string, 2> plays;
    for (std::size_t i = 0; i < 2; ++i) {
      for (const std::string& p : r.plays[i]) plays[i] += (plays[i].empty() ? "" : ", ") + p;
    }
    table.rows.push_back(
        {number_cell(std::to_string(r.seed)), number_cell(std::to_string(r.goals.yellow)),
         number_cell(std::to_string(r.goals.blue)), text_cell(to_string(r.possession)),
         text_cell(plays[0]), text_cell(plays[1]), code_cell(r.log_digest.substr(0, 16))});
  }
  return html_table(table);
}

std::string mcnemar_text(const std::string& what, const McNemar& m) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%s: A only %lld, B only %lld of %lld pairs; exact McNemar p = %.3g.", what.c_str(),
                static_cast<long long>(m.a_only), static_cast<long long>(m.b_only),
                static_cast<long long>(m.n), m.p);
  return buf;
}

}  // namespace

std::string branch_html(const BranchResult& r, const std::string& command) {
  HtmlPage page;
  page.title = "Branch of " + r.log + " at frame " + std::to_string(r.frame);
  page.command = command;
  char t[64];
  std::snprintf(t, sizeof t, "%.3f s (tick %lld)", r.t_s, static_cast<long long>(r.tick));
  page.facts = {{"moment", t},
                {"phase", r.phase},
                {"score", std::to_string(r.score.yellow) + " : " + std::to_string(r.score.blue)},
                {"each run", fixed_text(r.for_s, 1) + " s"},
                {"seeds", std::to_string(r.runs.size())}};
  for (TeamColour c : sim::wire::kBothTeams) {
    const std::size_t i = sim::wire::index(c);
    page.facts.push_back(
        {colour_name(c), r.names[i] + (r.starts[i].empty() ? "" : ": " + r.starts[i])});
  }
  if (!r.side) {
    page.contents = {{"outcomes", "Outcomes"}, {"runs", "Runs"}};
    page.body = html_section("outcomes", "Outcomes", outcomes_html(r.runs)) +
                html_section("runs", "Runs", runs_html(r.runs));
    return html_page(page);
  }
  const BranchPairedTests tests = paired_tests(r);
  const std::string side = colour_name(*r.side);
  char wilcoxon[200];
  std::snprintf(wilcoxon, sizeof wilcoxon,
                "Goal difference of %s (for - against), B - A: mean %+.2f; Wilcoxon signed-rank "
                "n = %d (%d ties dropped), p = %.3g.",
                side.c_str(), tests.mean_difference, tests.goal_difference.n,
                tests.goal_difference.zeros_dropped, tests.goal_difference.p_value);
  page.facts.push_back({"A on " + side, r.a_name + ": " + r.a_start});
  page.facts.push_back({"B on " + side, r.b_name + ": " + r.b_start});
  page.contents = {{"paired", "A against B"}, {"a", "A"}, {"b", "B"}};
  page.body =
      html_section("paired", "A against B",
                   html_paragraph(mcnemar_text("Goal for " + side, tests.goal_for)) +
                       html_paragraph(mcnemar_text("Goal against " + side, tests.goal_against)) +
                       html_paragraph(wilcoxon)) +
      html_section("a", "A: " + r.a_name, outcomes_html(r.runs) + runs_html(r.runs)) +
      html_section("b", "B: " + r.b_name, outcomes_html(r.runs_b) + runs_html(r.runs_b));
  return html_page(page);
}

}  // namespace arena

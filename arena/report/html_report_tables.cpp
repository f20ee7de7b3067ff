// The paper's tables and the standings as HTML (html_report_tables.h).
#include "arena/report/html_report_tables.h"

#include <cmath>

#include "arena/report/html_document.h"

namespace arena {

namespace {

std::optional<std::pair<double, double>> pair_of(const std::optional<Interval>& i) {
  if (!i) return std::nullopt;
  return std::pair{i->low, i->high};
}

std::string count_text(double v) {
  return std::fabs(v - std::round(v)) < 1e-9 ? fixed_text(v, 0) : fixed_text(v, 1);
}

// "+2", "0", "-1".
std::string signed_text(int v) {
  std::string out = v > 0 ? "+" : "";
  out += std::to_string(v);
  return out;
}

std::vector<HtmlCell> record_cells(const Record& r) {
  return {number_cell(std::to_string(r.played)),
          number_cell(std::to_string(r.wins)),
          number_cell(std::to_string(r.draws)),
          number_cell(std::to_string(r.losses)),
          number_cell(std::to_string(r.goals_for)),
          number_cell(std::to_string(r.goals_against)),
          number_cell(signed_text(r.goal_difference)),
          number_cell(std::to_string(r.points)),
          number_cell(fixed_text(r.mean_goal_difference, 2)),
          number_cell(interval_text(pair_of(r.mean_goal_difference_ci), 2)),
          number_cell(percent_text(r.win_rate, 1)),
          number_cell(interval_text(r.win_rate_ci
                                        ? std::optional<std::pair<double, double>>(std::pair{
                                              100 * r.win_rate_ci->low, 100 * r.win_rate_ci->high})
                                        : std::nullopt,
                                    1))};
}

const std::vector<std::string> kRecordHeader = {
    "P", "W", "D", "L", "GF", "GA", "GD", "Pts", "mean GD", "95% CI", "win %", "95% CI"};

std::vector<CellKind> numbers_after(std::size_t text_columns, std::size_t number_columns) {
  std::vector<CellKind> k(text_columns, CellKind::kText);
  k.insert(k.end(), number_columns, CellKind::kNumber);
  return k;
}

}  // namespace

std::string usage_table_html(const std::vector<TableRow>& rows, const std::string& caption) {
  HtmlTable t;
  t.caption = caption;
  t.header = {"Play", "weight", "Sel", "Sel %"};
  t.header_kinds = numbers_after(1, 3);
  for (const TableRow& r : rows) {
    t.rows.push_back({text_cell(r.play), number_cell(fixed_text(r.weight, 3)),
                      number_cell(count_text(r.selections)),
                      number_cell(fixed_text(r.selection_percent, 1) + "%")});
  }
  if (rows.empty()) return html_paragraph(caption + ": no plays.");
  return html_table(t);
}

std::string transition_table_html(const std::vector<TransitionTotal>& rows,
                                  const std::string& caption) {
  if (rows.empty()) return html_paragraph(caption + ": no skill transitions recorded.");
  HtmlTable t;
  t.caption = caption;
  t.css_class = "table11";
  t.header = {"Skill", "Cause", "Transition", "Count", "Percent"};
  t.header_kinds = numbers_after(3, 2);
  for (const TransitionTotal& r : rows) {
    t.rows.push_back({r.first_of_skill ? heading_cell(r.skill) : text_cell(""), text_cell(r.cause),
                      text_cell(r.to), number_cell(std::to_string(r.count)),
                      number_cell(fixed_text(r.percent, 2) + "%")});
  }
  return html_table(t);
}

std::string standings_table_html(const Standings& s) {
  HtmlTable t;
  t.caption = "Teams, ranked by points, goal difference, goals for; intervals at " +
              fixed_text(100 * s.level, 0) +
              "% (mean goal difference per match: percentile bootstrap; win rate: Wilson)";
  t.header = {"#", "Team"};
  t.header.insert(t.header.end(), kRecordHeader.begin(), kRecordHeader.end());
  t.header_kinds = numbers_after(2, kRecordHeader.size());
  t.header_kinds[0] = CellKind::kNumber;
  for (std::size_t i = 0; i < s.teams.size(); ++i) {
    std::vector<HtmlCell> row = {number_cell(std::to_string(i + 1)), text_cell(s.teams[i].team)};
    const std::vector<HtmlCell> cells = record_cells(s.teams[i].record);
    row.insert(row.end(), cells.begin(), cells.end());
    t.rows.push_back(std::move(row));
  }
  std::string out = s.teams.empty() ? html_paragraph("No finished matches.") : html_table(t);
  if (s.self_matches > 0) {
    out += html_paragraph(std::to_string(s.self_matches) +
                          " matches of a team against itself are left out of the standings.");
  }
  return out;
}

std::string pairings_table_html(const Standings& s) {
  if (s.pairings.empty()) return html_paragraph("No pairings.");
  HtmlTable t;
  t.caption = "Pairings, each from team A's view (both colour assignments)";
  t.header = {"Team A", "Team B"};
  t.header.insert(t.header.end(), kRecordHeader.begin(), kRecordHeader.end());
  t.header_kinds = numbers_after(2, kRecordHeader.size());
  for (const PairingStanding& p : s.pairings) {
    std::vector<HtmlCell> row = {text_cell(p.team_a), text_cell(p.team_b)};
    const std::vector<HtmlCell> cells = record_cells(p.record);
    row.insert(row.end(), cells.begin(), cells.end());
    t.rows.push_back(std::move(row));
  }
  return html_table(t);
}

}  // namespace arena

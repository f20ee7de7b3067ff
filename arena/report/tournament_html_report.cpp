// The HTML report of a tournament folder (tournament_html_report.h).
#include "arena/report/tournament_html_report.h"

#include <algorithm>

#include "arena/report/game_quality_html.h"
#include "arena/report/html_document.h"
#include "arena/report/html_report_tables.h"
#include "arena/report/team_totals_report.h"
#include "stp/plays/play.h"

namespace arena {

namespace {

std::string string_or(const Json& j, const char* key, const std::string& fallback) {
  return j.contains(key) && j.at(key).is_string() ? j.at(key).get<std::string>() : fallback;
}

std::string integer_text(const Json& j, const char* key) {
  if (!j.contains(key) || !j.at(key).is_number_integer()) return "\u2013";
  return j.at(key).is_number_unsigned() ? std::to_string(j.at(key).get<std::uint64_t>())
                                        : std::to_string(j.at(key).get<std::int64_t>());
}

std::string score_text(const Json& e) {
  if (!e.contains("score") || !e.at("score").is_object()) return "\u2013";
  return integer_text(e.at("score"), "yellow") + " : " + integer_text(e.at("score"), "blue");
}

std::vector<TableRow> usage_rows(const TeamTotals& t) {
  std::vector<TableRow> rows;
  for (const PlayTotal& p : t.plays)
    rows.push_back({p.play, p.mean_weight, static_cast<double>(p.selections), p.selection_percent});
  return rows;
}

std::string results_text(const TeamTotals& t) {
  std::string text;
  for (std::size_t i = 0; i < t.results.size(); ++i) {
    if (!text.empty()) text += ", ";
    text += std::to_string(t.results[i]) + " " +
            stp::plays::to_string(static_cast<stp::plays::PlayResult>(i));
  }
  return text;
}

std::string plays_section(const std::vector<TeamTotals>& totals) {
  std::string out = html_paragraph(
      "Each team's plays over its matches, in the form of the paper's Tables 9 and 10: weight is "
      "the play's weight at the end of a match, averaged over the matches; Sel the selections "
      "summed over the matches and Sel % their share of the team's selections.");
  bool any = false;
  for (const TeamTotals& t : totals) {
    if (t.plays.empty()) continue;
    any = true;
    const std::string caption = "Plays of " + t.team + " over " + std::to_string(t.matches) +
                                " matches (" + (t.rule.empty() ? "?" : t.rule) +
                                " weights); results: " + results_text(t);
    out += html_subsection(t.team, usage_table_html(usage_rows(t), caption));
  }
  if (!any) out += html_paragraph("No team with a playbook.");
  return out;
}

std::string transitions_section(const std::vector<TeamTotals>& totals) {
  std::string out = html_paragraph(
      "Skill transitions of each team's robots summed over its matches, laid out as the paper's "
      "Table 11: the percent is of all transitions out of the row's skill.");
  for (const TeamTotals& t : totals) {
    out += html_subsection(
        t.team, transition_table_html(t.transitions, "Table 11 for " + t.team + " over " +
                                                         std::to_string(t.matches) + " matches"));
  }
  return out;
}

std::string perception_section(const std::vector<TeamTotals>& totals) {
  HtmlTable t;
  t.caption = "Perception errors, mean over each team's matches (RMS of each match)";
  t.header = {"Team", "matches", "ball mm (seen)", "ball seen", "own robots mm", "opponents mm"};
  t.header_kinds = {CellKind::kText,   CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber};
  for (const TeamTotals& team : totals) {
    if (!team.perception) continue;
    const PerceptionMean& p = *team.perception;
    t.rows.push_back(
        {text_cell(team.team), number_cell(std::to_string(p.matches)),
         number_cell(fixed_text(p.ball_mm, 1)), number_cell(percent_text(p.ball_seen_fraction, 1)),
         number_cell(fixed_text(p.own_mm, 1)), number_cell(fixed_text(p.opponents_mm, 1))});
  }
  return t.rows.empty() ? html_paragraph("No perceiving team.") : html_table(t);
}

std::string matches_table(const TournamentHtmlInput& in) {
  if (in.entries.empty()) return html_paragraph("No matches in the journal.");
  HtmlTable t;
  t.caption =
      "Every match of the journal; wall time is the only figure that differs between identical "
      "runs, and the command replays the match with the same log digest";
  t.header = {"#", "yellow", "blue", "seed", "score", "log digest", "wall s", "replay"};
  t.header_kinds = {CellKind::kNumber, CellKind::kText, CellKind::kText,   CellKind::kNumber,
                    CellKind::kNumber, CellKind::kText, CellKind::kNumber, CellKind::kText};
  t.css_class = "matches";
  const bool watch = std::any_of(in.views.begin(), in.views.end(),
                                 [](const std::string& v) { return !v.empty(); });
  if (watch) {
    t.header.push_back("watch");
    t.header_kinds.push_back(CellKind::kText);
  }
  for (std::size_t i = 0; i < in.entries.size(); ++i) {
    const Json& e = in.entries[i];
    const bool failed = e.contains("error");
    std::string wall = "\u2013";
    if (e.contains("wall") && e.at("wall").is_object() && e.at("wall").contains("wall_time_s") &&
        e.at("wall").at("wall_time_s").is_number())
      wall = fixed_text(e.at("wall").at("wall_time_s").get<double>(), 1);
    t.rows.push_back(
        {number_cell(integer_text(e, "index")), text_cell(string_or(e, "yellow", "?")),
         text_cell(string_or(e, "blue", "?")), number_cell(integer_text(e, "seed")),
         failed ? text_cell("failed: " + string_or(e, "error", "")) : number_cell(score_text(e)),
         code_cell(string_or(e, "log_digest", "").substr(0, 12)), number_cell(wall),
         code_cell(i < in.replay.size() ? in.replay[i] : "")});
    if (!watch) continue;
    const std::string view = i < in.views.size() ? in.views[i] : "";
    t.rows.back().push_back(view.empty() ? text_cell("\u2013") : link_cell("view", view));
  }
  return html_table(t);
}

}  // namespace

void HtmlSections::add(const std::string& id, const std::string& heading,
                       const std::string& content) {
  body += html_section(id, heading, content);
  contents.emplace_back(id, heading);
}

std::vector<std::string> report_teams(const Standings& standings,
                                      const std::vector<Json>& entries) {
  std::vector<std::string> teams;
  for (const TeamStanding& t : standings.teams) teams.push_back(t.team);
  for (const Json& e : entries) {
    for (const char* colour : {"yellow", "blue"}) {
      const std::string name = string_or(e, colour, "");
      if (!name.empty() && std::find(teams.begin(), teams.end(), name) == teams.end())
        teams.push_back(name);
    }
  }
  return teams;
}

void add_tournament_sections(const TournamentHtmlInput& in, HtmlSections& s) {
  const std::vector<TeamTotals> totals =
      team_totals(in.entries, report_teams(in.standings, in.entries));
  s.add("standings", "Standings", standings_table_html(in.standings));
  s.add("pairings", "Pairings", pairings_table_html(in.standings));
  s.add("plays", "Plays (Tables 9 and 10)", plays_section(totals));
  s.add("skills", "Skill transitions (Table 11)", transitions_section(totals));
  s.add("perception", "Perception errors", perception_section(totals));
  add_quality_section(in, s);
  add_match_rows_section(in, s);
}

void add_quality_section(const TournamentHtmlInput& in, HtmlSections& s) {
  s.add("quality", "Game quality",
        quality_totals_html(
            quality_totals(in.entries, report_teams(in.standings, in.entries), true)));
}

void add_match_rows_section(const TournamentHtmlInput& in, HtmlSections& s) {
  s.add("matches", "Matches", matches_table(in));
}

std::string batch_page(const TournamentHtmlInput& in, const HtmlSections& s) {
  HtmlPage page;
  page.title = in.title;
  page.command = in.command;
  page.facts = in.facts;
  page.contents = s.contents;
  page.body = s.body;
  return html_page(page);
}

std::string tournament_html(const TournamentHtmlInput& in) {
  HtmlSections s;
  add_tournament_sections(in, s);
  return batch_page(in, s);
}

}  // namespace arena

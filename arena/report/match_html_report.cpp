// The HTML report of a match (match_html_report.h).
#include "arena/report/match_html_report.h"

#include "arena/io/html_escape.h"
#include "arena/report/game_quality_html.h"
#include "arena/report/html_document.h"
#include "arena/report/html_report_tables.h"
#include "arena/report/tournament_html_report.h"

namespace arena {

namespace {

const MatchTeam& team_of(const MatchSetup& setup, sim::wire::TeamColour c) {
  return c == sim::wire::TeamColour::kYellow ? setup.yellow : setup.blue;
}

std::string team_title(const MatchSetup& setup, sim::wire::TeamColour c) {
  return team_of(setup, c).name + " (" + std::string(sim::wire::to_string(c)) + ")";
}

std::string score_section(const MatchSetup& setup, const MatchSummary& s) {
  std::string out = html_paragraph(
      team_title(setup, sim::wire::TeamColour::kYellow) + " " + std::to_string(s.score.yellow) +
      " : " + std::to_string(s.score.blue) + " " + team_title(setup, sim::wire::TeamColour::kBlue));
  HtmlTable t;
  t.caption = "Referee decisions (goal times in simulated seconds)";
  t.header = {"t s", "decision", "for", "detail"};
  t.header_kinds = {CellKind::kNumber};
  for (const sim::RefereeEvent& e : s.referee_events) {
    t.rows.push_back({number_cell(fixed_text(s.rate.seconds(e.time), 1)),
                      e.kind == "goal" ? heading_cell(e.kind) : text_cell(e.kind),
                      text_cell(e.team ? std::string(sim::wire::to_string(*e.team)) : ""),
                      text_cell(e.detail)});
  }
  return out + (t.rows.empty() ? html_paragraph("No referee decisions.") : html_table(t));
}

std::vector<TableRow> usage_rows(const std::vector<stp::plays::PlayUsage>& usage) {
  std::vector<TableRow> rows;
  for (const stp::plays::PlayUsage& u : usage)
    rows.push_back(
        {u.name, u.weight, static_cast<double>(u.selections), 100.0 * u.selection_fraction});
  return rows;
}

std::string records_table(const TeamPlaySummary& p) {
  HtmlTable t;
  t.caption =
      "Every play the team ran, in order (credited: its weight was updated with the result)";
  t.header = {"#", "play", "start s", "end s", "result", "cause", "credited", "p"};
  t.header_kinds = {CellKind::kNumber, CellKind::kText, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kText,   CellKind::kText, CellKind::kText,   CellKind::kNumber};
  for (std::size_t i = 0; i < p.history.size(); ++i) {
    const stp::plays::PlayRecord& r = p.history[i];
    std::string result = r.result ? stp::plays::to_string(*r.result) : "running";
    if (r.late_result) result += ", then " + std::string(stp::plays::to_string(*r.late_result));
    const bool credited = r.credited || r.late_result.has_value();
    t.rows.push_back({number_cell(std::to_string(i + 1)), text_cell(r.name),
                      number_cell(fixed_text(r.start_s, 1)),
                      number_cell(r.end_s ? fixed_text(*r.end_s, 1) : "\u2013"), text_cell(result),
                      text_cell(r.cause ? stp::plays::to_string(*r.cause) : ""),
                      text_cell(credited ? (r.late_result ? "late" : "yes") : "no"),
                      number_cell(fixed_text(r.probability, 3))});
  }
  return t.rows.empty() ? html_paragraph("No plays ran.") : html_table(t);
}

std::string plays_section(const MatchSetup& setup, const MatchSummary& s) {
  std::string out;
  for (const TeamPlaySummary& p : s.plays) {
    const std::string who = team_title(setup, p.team);
    std::string part =
        html_paragraph(std::to_string(p.history.size()) + " plays under " + p.rule + " weights.");
    part += records_table(p);
    if (p.half_time)
      part += usage_table_html(usage_rows(*p.half_time),
                               "Weights at the end of the first half, " + who + " (Tables 9, 10)");
    part += usage_table_html(usage_rows(p.end), "Weights at the end of the match, " + who);
    out += html_subsection(who, part);
  }
  return out.empty() ? html_paragraph("No team with a playbook.") : out;
}

std::string skills_section(const MatchSetup& setup, const MatchSummary& s) {
  std::string out;
  for (const TeamSkillSummary& t : s.skills) {
    stp::skills::TransitionStats team;
    for (const stp::RobotSkillStats& r : t.robots) team.merge(r.transitions);
    const std::vector<TransitionTotal> rows = transition_totals(team);
    const std::string who = team_title(setup, t.team);
    out += html_subsection(
        who, transition_table_html(rows, "Table 11 for " + who + ", " +
                                             std::to_string(t.robots.size()) + " robots summed"));
  }
  return out.empty() ? html_paragraph("No acting team.") : out;
}

std::string perception_section(const MatchSetup& setup, const MatchSummary& s) {
  if (s.perception.empty()) return html_paragraph("No perceiving team.");
  HtmlTable t;
  t.caption = "Perception errors: each team's belief against the truth (RMS)";
  t.header = {"team",          "ball mm (seen)", "ball seen",    "ball mm (unseen)",
              "own robots mm", "own ids right",  "opponents mm", "calibration"};
  t.header_kinds = {CellKind::kText,   CellKind::kNumber, CellKind::kNumber, CellKind::kNumber,
                    CellKind::kNumber, CellKind::kNumber, CellKind::kNumber, CellKind::kText};
  for (const PerceptionReport& r : s.perception) {
    t.rows.push_back({text_cell(team_title(setup, r.team)),
                      number_cell(fixed_text(r.ball_seen_m.rms() * 1000, 1)),
                      number_cell(percent_text(r.ball_seen_fraction(), 1)),
                      number_cell(fixed_text(r.ball_unseen_m.rms() * 1000, 1)),
                      number_cell(fixed_text(r.own_position_m.rms() * 1000, 1)),
                      number_cell(percent_text(r.own_ids_correct_fraction(), 1)),
                      number_cell(fixed_text(r.opponent_position_m.rms() * 1000, 1)),
                      text_cell(r.calibration.status)});
  }
  return html_table(t);
}

}  // namespace

std::string match_html(const MatchSetup& setup, const MatchSummary& s, const std::string& replay,
                       const std::string& view) {
  HtmlSections sections;
  if (!view.empty()) {
    sections.add("watch", "Watch the match",
                 "<p><a href=\"" + xml_escaped(view) + "\">" + xml_escaped(view) +
                     "</a>: the replay page of the log (arena view), the field and every "
                     "robot's tactic frame by frame.</p>\n");
  }
  sections.add("score", "Score and referee decisions", score_section(setup, s));
  sections.add("plays", "Plays (Tables 9 and 10)", plays_section(setup, s));
  sections.add("skills", "Skill transitions (Table 11)", skills_section(setup, s));
  sections.add("perception", "Perception errors", perception_section(setup, s));
  sections.add("quality", "Game quality",
               match_quality_html(s.quality, team_title(setup, sim::wire::TeamColour::kYellow),
                                  team_title(setup, sim::wire::TeamColour::kBlue)));
  HtmlPage page;
  page.title = "Match: " + team_title(setup, sim::wire::TeamColour::kYellow) + " vs " +
               team_title(setup, sim::wire::TeamColour::kBlue) + ", seed " + std::to_string(s.seed);
  page.command = replay;
  page.facts = {{"score", std::to_string(s.score.yellow) + " : " + std::to_string(s.score.blue)},
                {"halves", fixed_text(setup.config.world.referee.half_duration_s, 0) + " s each"},
                {"simulated", fixed_text(s.rate.seconds(s.ticks), 1) + " s, " +
                                  std::to_string(s.frames) + " frame lines"},
                {"log digest", s.log_digest},
                {"yellow config", setup.yellow.setup.source},
                {"blue config", setup.blue.setup.source}};
  page.contents = sections.contents;
  page.body = sections.body;
  return html_page(page);
}

}  // namespace arena

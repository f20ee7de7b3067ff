// The HTML report of a tournament folder: DIR/report.html, written by
// `arena tournament` and `arena merge` (tournament_cli.h), and the tournament part of the A/B
// and regret pages. From the journal lines and the standings alone:
//   - the standings table with its intervals and the pairings table (standings.h);
//   - per team: play usage in the form of Tables 9 and 10 (selections summed over its matches,
//     final weight averaged) and its play results; Table 11 summed over its matches; its
//     perception errors averaged over its matches (team_totals_report.h); its game-quality
//     figures against each opponent and over all, with 95 % intervals (game_quality_totals.h);
//   - one row per match: index, yellow, blue, seed, score, log digest prefix, wall time (the
//     journal's "wall", the only value that differs between identical runs) and the command that
//     replays it (tournament.h, replay_command), or the error of a match that failed; and, when
//     some match's log was kept, a link to each kept match's replay page.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "arena/batch/standings.h"
#include "arena/io/json_reader.h"

namespace arena {

struct TournamentHtmlInput {
  std::string title;
  std::string command;  // the command line that made the folder
  std::vector<std::pair<std::string, std::string>> facts;
  Standings standings;
  std::vector<Json> entries;        // the journal lines, in journal order
  std::vector<std::string> replay;  // the replay command of each entry (empty: none known)
  // The replay page of each entry relative to the report, where its log was kept (empty: none).
  std::vector<std::string> views;
};

// The sections of a page, with their table of contents.
struct HtmlSections {
  std::string body;
  std::vector<std::pair<std::string, std::string>> contents;  // id, heading
  void add(const std::string& id, const std::string& heading, const std::string& content);
};

// The teams of the journal: the standings' order, then teams only in mirror matches.
std::vector<std::string> report_teams(const Standings& standings, const std::vector<Json>& entries);

// Standings, pairings, plays, Table 11, perception, game quality and matches, in that order.
void add_tournament_sections(const TournamentHtmlInput& input, HtmlSections& sections);
// Each team's game-quality figures against each opponent and over all (game_quality_html.h).
void add_quality_section(const TournamentHtmlInput& input, HtmlSections& sections);
// Only the per-match rows (the regret page's last section).
void add_match_rows_section(const TournamentHtmlInput& input, HtmlSections& sections);

// The page of a batch command: the input's title, command and facts over these sections.
std::string batch_page(const TournamentHtmlInput& input, const HtmlSections& sections);

std::string tournament_html(const TournamentHtmlInput& input);

}  // namespace arena

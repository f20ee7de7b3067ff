// The game-quality figures (game_quality.h) of many matches, per team, from the tournament
// journal's lines (their "quality", match_record.h): for `arena tournament`, `ab`, `regret`
// (their HTML pages, tournament_html_report.h) and the benchmark script (DIR/quality.txt and
// quality.json). Each figure of a team over its matches, against each opponent and over all:
//  - counts as a mean per 20 min of game time (each match's count x 1200 / its game_time_s, so
//    that matches of other lengths compare), with the percentile bootstrap interval of the mean
//    (statistics.h) and n = matches;
//  - the possession share as the mean of the matches' shares, the same way;
//  - success rates (pass completion, shots on target, restarts ready) as the pooled proportion
//    of all the trials, with Wilson's interval and n = trials (each pass or restart counted as an
//    independent trial, the usual approximation).
// Intervals are at 95 %. A team's side of a line is its name under "yellow" or "blue" (both in a
// mirror match); lines with an "error" or without "quality" (journals written before it) are
// left out. The bootstrap draws from a stream named for the team, opponent and figure, on the
// sorted sample, so the same journal gives the same numbers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"

namespace arena {

enum class QualityFigureKind { kPer20Min, kShare, kProportion };

struct QualityFigure {
  std::string figure;  // what it is, e.g. "shots per 20 min"
  QualityFigureKind kind = QualityFigureKind::kPer20Min;
  bool target = false;          // one of the four game-quality targets (marked *)
  int n = 0;                    // matches, or trials for a proportion
  std::optional<double> value;  // the mean or the pooled proportion (a fraction)
  std::optional<Interval> ci;   // 95 %
  std::int64_t successes = 0;   // a proportion's
};

struct QualityTotals {
  std::string team;
  std::string opponent;  // empty: over all the team's matches
  int matches = 0;
  std::vector<QualityFigure> figures;  // the same figures, in the same order, for every team
};

// For each team of `teams` (in that order): a block per opponent it met (in the order first met)
// when `per_opponent`, then its block over all its matches.
std::vector<QualityTotals> quality_totals(const std::vector<Json>& entries,
                                          const std::vector<std::string>& teams, bool per_opponent);

// The figures as every block lists them: name, kind and target (n, value and ci empty).
std::vector<QualityFigure> quality_figure_kinds();

// One match's figure for one team: the count per 20 min of game time (kPer20Min), the share
// (kShare), or the successes and trials (kProportion).
struct MatchFigure {
  double value = 0.0;
  double successes = 0.0;
  double trials = 0.0;
};

// The figures of `team`'s side of one journal line, in quality_figure_kinds()' order (a mirror
// match: its yellow side); nothing when the line has an error, no quality for that side, or no
// game time. For the paired comparisons (paired_quality.h).
std::optional<std::vector<MatchFigure>> match_figures(const Json& entry, const std::string& team);

// The blocks as text, one figure a line: value, interval and n.
std::string quality_totals_text(const std::vector<QualityTotals>& totals);
Json to_json(const std::vector<QualityTotals>& totals);

// How a figure prints: "12.3 [10.1, 14.5]" or "54.2% [50.0%, 58.1%] (45/83)"; "–" for none.
std::string quality_value_text(const QualityFigure& f);

}  // namespace arena

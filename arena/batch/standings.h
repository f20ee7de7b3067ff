// The standings of a tournament from its match results: per team and per pairing,
// the league counts (played, won, drawn, lost, goals for and against, 3/1/0 points), the mean
// goal difference per match with a 95 % percentile-bootstrap interval and the win rate with a
// 95 % Wilson interval (arena/batch/statistics.h). The paper reports STP by its competition results
// (Sect. 6); this is the table a round robin of simulated matches produces.
//
// A pairing is the unordered pair of team names, played with both colour assignments; its
// record is seen from team_a, the name that sorts first. A match of a team against itself
// (a mirror match) says nothing about the team's strength and is left out of both tables,
// counted in Standings::self_matches.
//
// Determinism: the outcomes are put into a canonical order (seed, yellow, blue, goals) before
// anything is computed, so the standings do not depend on the order they were given in; each
// team's and each pairing's bootstrap draws from its own child of the stream passed in
// ("team/NAME", "pairing/LEN/A/B", LEN the length of A), so adding a team does not change
// another team's interval.
// Teams are ranked by points, then goal difference, then goals for (all descending), then
// name; pairings are sorted by (team_a, team_b).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arena/batch/statistics.h"
#include "arena/io/json_reader.h"
#include "sim/wire/random_stream.h"

namespace arena {

struct MatchOutcome {
  std::string yellow;  // team names
  std::string blue;
  int yellow_goals = 0;
  int blue_goals = 0;
  std::uint64_t seed = 0;
  bool operator==(const MatchOutcome&) const = default;
};

// One team's results, or one pairing's from its first team's view.
struct Record {
  int played = 0;
  int wins = 0;
  int draws = 0;
  int losses = 0;
  int goals_for = 0;
  int goals_against = 0;
  int goal_difference = 0;                          // goals_for - goals_against
  int points = 0;                                   // 3 a win, 1 a draw, 0 a loss
  double mean_goal_difference = 0.0;                // per match
  std::optional<Interval> mean_goal_difference_ci;  // 95 % percentile bootstrap
  double win_rate = 0.0;                            // wins / played (a draw is not a win)
  std::optional<Interval> win_rate_ci;              // 95 % Wilson
  bool operator==(const Record&) const = default;
};

struct TeamStanding {
  std::string team;
  Record record;
  bool operator==(const TeamStanding&) const = default;
};

struct PairingStanding {
  std::string team_a;  // sorts before team_b; the record is from team_a's view
  std::string team_b;
  Record record;
  bool operator==(const PairingStanding&) const = default;
};

struct Standings {
  std::vector<TeamStanding> teams;        // ranked (header comment)
  std::vector<PairingStanding> pairings;  // by (team_a, team_b)
  int self_matches = 0;                   // matches of a team against itself, left out
  double level = 0.95;                    // of the intervals, as computed
  bool operator==(const Standings&) const = default;
};

struct StandingsConfig {
  double level = 0.95;  // of both intervals
  int bootstrap_resamples = 10000;
};

Standings compute_standings(std::span<const MatchOutcome> outcomes, sim::wire::RandomStream& rng,
                            const StandingsConfig& config = {});

// {"teams": [{"team", "played", ..., "mean_goal_difference_ci": [low, high] or null, ...}],
//  "pairings": [{"team_a", "team_b", ...}], "self_matches": n, "level": 0.95}; rates as
// fractions.
Json to_json(const Standings& standings);

// A plain-text table for the terminal, columns aligned: team, P, W, D, L, GF, GA, GD, Pts,
// mean GD [CI], win % [CI]; then the pairings in the same columns.
std::string format_table(const Standings& standings);

}  // namespace arena

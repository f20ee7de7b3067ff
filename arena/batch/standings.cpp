// Tournament standings from match outcomes; the rules are in standings.h.
#include "arena/batch/standings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <utility>

#include "arena/io/number_format.h"

namespace arena {
namespace {

// A record being filled, with the per-match goal differences for its bootstrap.
struct Tally {
  Record record;
  std::vector<double> goal_differences;  // in the canonical order of the matches
};

void add_match(Tally& tally, int goals_for, int goals_against) {
  Record& r = tally.record;
  ++r.played;
  r.goals_for += goals_for;
  r.goals_against += goals_against;
  if (goals_for > goals_against) {
    ++r.wins;
    r.points += 3;
  } else if (goals_for == goals_against) {
    ++r.draws;
    r.points += 1;
  } else {
    ++r.losses;
  }
  tally.goal_differences.push_back(static_cast<double>(goals_for - goals_against));
}

Record finish(const Tally& tally, sim::wire::RandomStream rng, const StandingsConfig& config) {
  Record r = tally.record;
  r.goal_difference = r.goals_for - r.goals_against;
  r.mean_goal_difference = mean(tally.goal_differences).value_or(0.0);
  r.mean_goal_difference_ci = bootstrap_mean_interval(tally.goal_differences, config.level,
                                                      config.bootstrap_resamples, rng);
  r.win_rate = r.played > 0 ? static_cast<double>(r.wins) / r.played : 0.0;
  r.win_rate_ci = wilson_interval(r.wins, r.played, config.level);
  return r;
}

// Stream names carry the length of the first name so that no two pairings share one, whatever
// characters the names hold ("a/b" + "c" and "a" + "b/c").
std::string pairing_stream_name(const std::string& a, const std::string& b) {
  return "pairing/" + std::to_string(a.size()) + "/" + a + "/" + b;
}

// Rounded to `decimals` first so that a value that prints as zero prints without a sign.
std::string rounded_fixed(double x, int decimals, bool sign) {
  const double scale = std::pow(10.0, decimals);
  double rounded = std::round(x * scale) / scale;
  if (rounded == 0.0) rounded = 0.0;  // -0.0 becomes +0.0
  return sign && rounded != 0.0 ? signed_fixed(rounded, decimals) : fixed(rounded, decimals);
}

std::string signed_int(int x) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, x > 0 ? "%+d" : "%d", x);
  return buffer;
}

std::string with_interval(const std::string& value, const std::optional<Interval>& ci, int decimals,
                          bool sign, double scale) {
  if (!ci) return value + " [none]";
  return value + " [" + rounded_fixed(ci->low * scale, decimals, sign) + ", " +
         rounded_fixed(ci->high * scale, decimals, sign) + "]";
}

std::vector<std::string> record_cells(const std::string& name, const Record& r) {
  return {
      name,
      std::to_string(r.played),
      std::to_string(r.wins),
      std::to_string(r.draws),
      std::to_string(r.losses),
      std::to_string(r.goals_for),
      std::to_string(r.goals_against),
      signed_int(r.goal_difference),
      std::to_string(r.points),
      with_interval(rounded_fixed(r.mean_goal_difference, 2, true), r.mean_goal_difference_ci, 2,
                    true, 1.0),
      with_interval(rounded_fixed(100.0 * r.win_rate, 1, false), r.win_rate_ci, 1, false, 100.0)};
}

// Columns padded to their widest cell, two spaces apart; the first column (names) is
// left-aligned, the numbers right-aligned.
std::string aligned(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      if (c > 0) line += "  ";
      line += c == 0 ? row[c] + pad : pad + row[c];
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

Json interval_json(const std::optional<Interval>& ci) {
  if (!ci) return Json();
  return Json::array({ci->low, ci->high});
}

Json record_json(Json j, const Record& r) {
  j["played"] = r.played;
  j["wins"] = r.wins;
  j["draws"] = r.draws;
  j["losses"] = r.losses;
  j["goals_for"] = r.goals_for;
  j["goals_against"] = r.goals_against;
  j["goal_difference"] = r.goal_difference;
  j["points"] = r.points;
  j["mean_goal_difference"] = r.mean_goal_difference;
  j["mean_goal_difference_ci"] = interval_json(r.mean_goal_difference_ci);
  j["win_rate"] = r.win_rate;
  j["win_rate_ci"] = interval_json(r.win_rate_ci);
  return j;
}

}  // namespace

Standings compute_standings(std::span<const MatchOutcome> outcomes, sim::wire::RandomStream& rng,
                            const StandingsConfig& config) {
  std::vector<MatchOutcome> sorted(outcomes.begin(), outcomes.end());
  const auto key = [](const MatchOutcome& m) {
    return std::tie(m.seed, m.yellow, m.blue, m.yellow_goals, m.blue_goals);
  };
  std::sort(sorted.begin(), sorted.end(),
            [&](const MatchOutcome& x, const MatchOutcome& y) { return key(x) < key(y); });

  Standings standings;
  standings.level = config.level;
  std::map<std::string, Tally> teams;  // ordered maps: the iteration order is the names'
  std::map<std::pair<std::string, std::string>, Tally> pairings;
  for (const MatchOutcome& m : sorted) {
    if (m.yellow == m.blue) {
      ++standings.self_matches;
      continue;
    }
    add_match(teams[m.yellow], m.yellow_goals, m.blue_goals);
    add_match(teams[m.blue], m.blue_goals, m.yellow_goals);
    if (m.yellow < m.blue) {
      add_match(pairings[{m.yellow, m.blue}], m.yellow_goals, m.blue_goals);
    } else {
      add_match(pairings[{m.blue, m.yellow}], m.blue_goals, m.yellow_goals);
    }
  }

  for (const auto& [name, tally] : teams) {
    standings.teams.push_back({name, finish(tally, rng.child("team/" + name), config)});
  }
  std::sort(standings.teams.begin(), standings.teams.end(),
            [](const TeamStanding& x, const TeamStanding& y) {
              const Record& a = x.record;
              const Record& b = y.record;
              return std::tie(b.points, b.goal_difference, b.goals_for, x.team) <
                     std::tie(a.points, a.goal_difference, a.goals_for, y.team);
            });
  for (const auto& [names, tally] : pairings) {
    standings.pairings.push_back(
        {names.first, names.second,
         finish(tally, rng.child(pairing_stream_name(names.first, names.second)), config)});
  }
  return standings;
}

Json to_json(const Standings& standings) {
  Json teams = Json::array();
  for (const TeamStanding& t : standings.teams) {
    teams.push_back(record_json(Json{{"team", t.team}}, t.record));
  }
  Json pairings = Json::array();
  for (const PairingStanding& p : standings.pairings) {
    pairings.push_back(record_json(Json{{"team_a", p.team_a}, {"team_b", p.team_b}}, p.record));
  }
  Json j;
  j["teams"] = std::move(teams);
  j["pairings"] = std::move(pairings);
  j["self_matches"] = standings.self_matches;
  j["level"] = standings.level;
  return j;
}

std::string format_table(const Standings& standings) {
  // Appended, not "[" + std::string: GCC 12 warns falsely (-Wrestrict) on literal + temporary.
  std::string ci = "[";
  ci += rounded_fixed(100.0 * standings.level, 0, false);
  ci += "% CI]";
  const std::vector<std::string> columns = {
      "P", "W", "D", "L", "GF", "GA", "GD", "Pts", "mean GD " + ci, "win % " + ci};
  std::vector<std::vector<std::string>> team_rows;
  team_rows.push_back({"team"});
  team_rows.back().insert(team_rows.back().end(), columns.begin(), columns.end());
  for (const TeamStanding& t : standings.teams) team_rows.push_back(record_cells(t.team, t.record));

  std::vector<std::vector<std::string>> pairing_rows;
  pairing_rows.push_back({"pairing (first team's view)"});
  pairing_rows.back().insert(pairing_rows.back().end(), columns.begin(), columns.end());
  for (const PairingStanding& p : standings.pairings) {
    pairing_rows.push_back(record_cells(p.team_a + " vs " + p.team_b, p.record));
  }

  std::string out = aligned(team_rows);
  out += "\n";
  out += aligned(pairing_rows);
  if (standings.self_matches > 0) {
    out += "\n";
    out += std::to_string(standings.self_matches);
    out += " match(es) of a team against itself left out\n";
  }
  return out;
}

}  // namespace arena

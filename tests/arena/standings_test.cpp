// Tests for tournament standings (arena/batch/standings.cpp): the league counts of a hand-made
// round robin of three teams, per team and per pairing; the tie-breaks (points, goal difference,
// goals for, name); mirror matches left out; independence from the order of the outcomes and
// from the other teams; and the JSON and text renderings.
#include "arena/batch/standings.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace arena {
namespace {

using sim::wire::RandomStream;

StandingsConfig fast_config() {
  StandingsConfig c;
  c.bootstrap_resamples = 2000;
  return c;
}

// Each pairing on two seeds with both colour assignments, and one mirror match.
//   seed 1: alpha 2-0 bravo, bravo 1-1 alpha
//   seed 2: alpha 0-1 charlie, charlie 0-3 alpha
//   seed 3: bravo 2-1 charlie, charlie 2-2 bravo
//   seed 4: charlie 1-1 charlie (left out)
// alpha:   W D L W, GF 6 GA 2, GD +4, 7 points, goal differences 2, 0, -1, 3
// bravo:   L D W D, GF 5 GA 6, GD -1, 5 points, goal differences -2, 0, 1, 0
// charlie: W L L D, GF 4 GA 7, GD -3, 4 points, goal differences 1, -3, -1, 0
std::vector<MatchOutcome> round_robin() {
  return {{"alpha", "bravo", 2, 0, 1},    {"bravo", "alpha", 1, 1, 1},
          {"alpha", "charlie", 0, 1, 2},  {"charlie", "alpha", 0, 3, 2},
          {"bravo", "charlie", 2, 1, 3},  {"charlie", "bravo", 2, 2, 3},
          {"charlie", "charlie", 1, 1, 4}};
}

void expect_counts(const Record& r, int p, int w, int d, int l, int gf, int ga, int pts) {
  EXPECT_EQ(r.played, p);
  EXPECT_EQ(r.wins, w);
  EXPECT_EQ(r.draws, d);
  EXPECT_EQ(r.losses, l);
  EXPECT_EQ(r.goals_for, gf);
  EXPECT_EQ(r.goals_against, ga);
  EXPECT_EQ(r.goal_difference, gf - ga);
  EXPECT_EQ(r.points, pts);
}

TEST(StandingsTest, CountsAHandMadeRoundRobin) {
  RandomStream rng(1, "standings");
  const std::vector<MatchOutcome> outcomes = round_robin();
  const Standings s = compute_standings(outcomes, rng, fast_config());
  ASSERT_EQ(s.teams.size(), 3u);
  EXPECT_EQ(s.self_matches, 1);
  EXPECT_EQ(s.teams[0].team, "alpha");
  EXPECT_EQ(s.teams[1].team, "bravo");
  EXPECT_EQ(s.teams[2].team, "charlie");
  expect_counts(s.teams[0].record, 4, 2, 1, 1, 6, 2, 7);
  expect_counts(s.teams[1].record, 4, 1, 2, 1, 5, 6, 5);
  expect_counts(s.teams[2].record, 4, 1, 1, 2, 4, 7, 4);
  EXPECT_EQ(s.teams[0].record.mean_goal_difference, 1.0);
  EXPECT_EQ(s.teams[1].record.mean_goal_difference, -0.25);
  EXPECT_EQ(s.teams[2].record.mean_goal_difference, -0.75);
  EXPECT_EQ(s.teams[0].record.win_rate, 0.5);
  EXPECT_EQ(s.teams[2].record.win_rate, 0.25);
  // Win rate intervals are Wilson's at 95 %; the bootstrap interval of alpha's goal
  // differences (2, 0, -1, 3) holds their mean and stays within their range.
  EXPECT_EQ(s.teams[0].record.win_rate_ci, wilson_interval(2, 4));
  const Interval gd = *s.teams[0].record.mean_goal_difference_ci;
  EXPECT_TRUE(gd.contains(1.0));
  EXPECT_GE(gd.low, -1.0);
  EXPECT_LE(gd.high, 3.0);
  EXPECT_LT(gd.low, gd.high);

  // Pairings from the view of the first name.
  ASSERT_EQ(s.pairings.size(), 3u);
  EXPECT_EQ(s.pairings[0].team_a, "alpha");
  EXPECT_EQ(s.pairings[0].team_b, "bravo");
  expect_counts(s.pairings[0].record, 2, 1, 1, 0, 3, 1, 4);
  EXPECT_EQ(s.pairings[1].team_a, "alpha");
  EXPECT_EQ(s.pairings[1].team_b, "charlie");
  expect_counts(s.pairings[1].record, 2, 1, 0, 1, 3, 1, 3);
  EXPECT_EQ(s.pairings[2].team_a, "bravo");
  EXPECT_EQ(s.pairings[2].team_b, "charlie");
  expect_counts(s.pairings[2].record, 2, 1, 1, 0, 4, 3, 4);
  EXPECT_EQ(s.pairings[2].record.mean_goal_difference, 0.5);
}

// Points first: c_big and b_small both beat a_loser (3 points each); c_big by more, so goal
// difference puts it first although its name sorts last.
TEST(StandingsTest, GoalDifferenceBreaksEqualPoints) {
  RandomStream rng(1, "standings");
  const std::vector<MatchOutcome> outcomes = {{"c_big", "a_loser", 3, 0, 1},
                                              {"a_loser", "b_small", 0, 1, 2}};
  const Standings s = compute_standings(outcomes, rng, fast_config());
  ASSERT_EQ(s.teams.size(), 3u);
  EXPECT_EQ(s.teams[0].team, "c_big");
  EXPECT_EQ(s.teams[1].team, "b_small");
  EXPECT_EQ(s.teams[2].team, "a_loser");
}

// Four teams, one draw each (1 point, goal difference 0): d2 and b2 drew 2-2, a0 and c0 drew
// 0-0. Goals for puts b2 and d2 ahead; within each level the name decides.
TEST(StandingsTest, GoalsForThenNameBreakTheRest) {
  RandomStream rng(1, "standings");
  const std::vector<MatchOutcome> outcomes = {{"d2", "b2", 2, 2, 1}, {"c0", "a0", 0, 0, 1}};
  const Standings s = compute_standings(outcomes, rng, fast_config());
  ASSERT_EQ(s.teams.size(), 4u);
  EXPECT_EQ(s.teams[0].team, "b2");
  EXPECT_EQ(s.teams[1].team, "d2");
  EXPECT_EQ(s.teams[2].team, "a0");
  EXPECT_EQ(s.teams[3].team, "c0");
  // The pairing is seen from the name that sorts first, whoever was yellow.
  EXPECT_EQ(s.pairings[0].team_a, "a0");
  EXPECT_EQ(s.pairings[1].team_a, "b2");
}

std::vector<MatchOutcome> random_tournament(std::uint64_t seed) {
  const std::vector<std::string> names = {"north", "south", "east", "west"};
  RandomStream rng(seed, "tournament");
  std::vector<MatchOutcome> outcomes;
  for (std::uint64_t s = 0; s < 15; ++s) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      for (std::size_t j = 0; j < names.size(); ++j) {
        if (i == j) continue;
        outcomes.push_back({names[i], names[j], static_cast<int>(rng.below(5)),
                            static_cast<int>(rng.below(4)), s});
      }
    }
  }
  return outcomes;  // 15 seeds x 12 ordered pairings = 180 matches
}

TEST(StandingsTest, DoNotDependOnTheOrderOfTheOutcomes) {
  std::vector<MatchOutcome> outcomes = random_tournament(42);
  RandomStream rng(7, "standings");
  const Standings reference = compute_standings(outcomes, rng, fast_config());
  EXPECT_EQ(reference.teams[0].record.played, 90);
  RandomStream shuffler(3, "shuffle");
  for (int round = 0; round < 3; ++round) {
    for (std::size_t i = outcomes.size() - 1; i > 0; --i) {  // Fisher-Yates
      std::swap(outcomes[i], outcomes[shuffler.below(i + 1)]);
    }
    RandomStream again(7, "standings");
    EXPECT_EQ(compute_standings(outcomes, again, fast_config()), reference) << round;
  }
  // The intervals are random, so a different stream gives different ones.
  RandomStream other(8, "standings");
  EXPECT_NE(compute_standings(outcomes, other, fast_config()).teams[0].record,
            reference.teams[0].record);
}

// Each team bootstraps from its own child stream: a pairing between two new teams, one of them
// sorting before every other name, leaves the others' intervals as they were. (90 matches a
// team make the resampled means fine-grained, so a shifted stream would show in the ends.)
TEST(StandingsTest, OtherTeamsDoNotShiftATeamsInterval) {
  std::vector<MatchOutcome> outcomes = random_tournament(42);
  RandomStream rng(1, "standings");
  const Standings before = compute_standings(outcomes, rng, fast_config());
  outcomes.push_back({"aardvark", "zebra", 3, 1, 9});
  outcomes.push_back({"zebra", "aardvark", 0, 0, 9});
  RandomStream again(1, "standings");
  const Standings after = compute_standings(outcomes, again, fast_config());
  ASSERT_EQ(after.teams.size(), 6u);
  const auto find = [](const Standings& s, const std::string& name) {
    for (const TeamStanding& t : s.teams) {
      if (t.team == name) return t.record;
    }
    return Record{};
  };
  for (const char* name : {"east", "north", "south", "west"}) {
    EXPECT_EQ(find(after, name), find(before, name)) << name;
  }
  EXPECT_EQ(after.pairings[0].team_a, "aardvark");
  EXPECT_EQ(std::vector(after.pairings.begin() + 1, after.pairings.end()), before.pairings);
}

TEST(StandingsTest, EmptyTournamentHasEmptyTables) {
  RandomStream rng(1, "standings");
  const Standings s = compute_standings({}, rng, fast_config());
  EXPECT_TRUE(s.teams.empty());
  EXPECT_TRUE(s.pairings.empty());
  EXPECT_EQ(to_json(s)["teams"].size(), 0u);
  EXPECT_NE(format_table(s).find("team"), std::string::npos);
}

TEST(StandingsTest, JsonCarriesEveryField) {
  RandomStream rng(1, "standings");
  const std::vector<MatchOutcome> outcomes = round_robin();
  const Standings s = compute_standings(outcomes, rng, fast_config());
  const Json j = to_json(s);
  ASSERT_EQ(j["teams"].size(), 3u);
  const Json& alpha = j["teams"][0];
  EXPECT_EQ(alpha["team"], "alpha");
  EXPECT_EQ(alpha["played"], 4);
  EXPECT_EQ(alpha["wins"], 2);
  EXPECT_EQ(alpha["draws"], 1);
  EXPECT_EQ(alpha["losses"], 1);
  EXPECT_EQ(alpha["goals_for"], 6);
  EXPECT_EQ(alpha["goals_against"], 2);
  EXPECT_EQ(alpha["goal_difference"], 4);
  EXPECT_EQ(alpha["points"], 7);
  EXPECT_EQ(alpha["mean_goal_difference"], 1.0);
  EXPECT_EQ(alpha["mean_goal_difference_ci"][0], s.teams[0].record.mean_goal_difference_ci->low);
  EXPECT_EQ(alpha["win_rate"], 0.5);
  EXPECT_EQ(alpha["win_rate_ci"][1], s.teams[0].record.win_rate_ci->high);
  ASSERT_EQ(j["pairings"].size(), 3u);
  EXPECT_EQ(j["pairings"][2]["team_a"], "bravo");
  EXPECT_EQ(j["pairings"][2]["team_b"], "charlie");
  EXPECT_EQ(j["pairings"][2]["points"], 4);
  EXPECT_EQ(j["self_matches"], 1);
  EXPECT_EQ(j["level"], 0.95);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The team block: a header and one line per team, every column right-aligned to the same
// end, so the lines have one length and "Pts" ends where the points end.
TEST(StandingsTest, TableAlignsItsColumns) {
  RandomStream rng(1, "standings");
  const std::vector<MatchOutcome> outcomes = round_robin();
  const Standings s = compute_standings(outcomes, rng, fast_config());
  const std::string table = format_table(s);
  const std::vector<std::string> lines = lines_of(table);
  ASSERT_GE(lines.size(), 9u);
  EXPECT_EQ(lines[0].rfind("team", 0), 0u);
  EXPECT_NE(lines[0].find("mean GD [95% CI]"), std::string::npos);
  EXPECT_NE(lines[0].find("win % [95% CI]"), std::string::npos);
  EXPECT_EQ(lines[1].rfind("alpha ", 0), 0u);
  EXPECT_EQ(lines[2].rfind("bravo ", 0), 0u);
  EXPECT_EQ(lines[3].rfind("charlie ", 0), 0u);
  for (int i = 1; i <= 3; ++i) EXPECT_EQ(lines[i].size(), lines[0].size()) << lines[i];
  const std::size_t pts_end = lines[0].find("Pts") + 3;
  EXPECT_EQ(lines[1].substr(pts_end - 1, 1), "7");
  EXPECT_EQ(lines[2].substr(pts_end - 1, 1), "5");
  EXPECT_NE(lines[1].find("+4"), std::string::npos);
  EXPECT_NE(lines[1].find("+1.00 ["), std::string::npos);
  EXPECT_NE(lines[1].find("50.0 ["), std::string::npos);
  EXPECT_NE(lines[3].find("-0.75 ["), std::string::npos);
  // Then a blank line and the pairings.
  EXPECT_TRUE(lines[4].empty());
  EXPECT_EQ(lines[5].rfind("pairing", 0), 0u);
  EXPECT_EQ(lines[6].rfind("alpha vs bravo ", 0), 0u);
  EXPECT_EQ(lines[8].rfind("bravo vs charlie ", 0), 0u);
  EXPECT_NE(table.find("1 match(es) of a team against itself left out"), std::string::npos);
}

}  // namespace
}  // namespace arena

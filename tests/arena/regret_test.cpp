// Tests for the adaptation regret report (arena/regret.cpp, issue 6 section 4): the regret curve
// of a synthetic selection stream against a known best play, the report's baselines and tables
// from synthetic journal lines, and which plays count as offensive.
#include "arena/regret.h"

#include <gtest/gtest.h>

#include "stp/plays/playbook.h"

namespace arena {
namespace {

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

TEST(RegretCurveTest, IsTheBestArmsRewardMinusTheRewardCollectedMeanOverRuns) {
  // Best fixed play pays 0.75 per selection. Run 1 collects 0.25, 1, 0.75; run 2 0.75, 0.25,
  // 0.25, 1 (the curve stops at the shortest run, 3 selections).
  const std::vector<SelectionRun> runs = {{{"a", "b", "a"}, {0.25, 1.0, 0.75}},
                                          {{"b", "b", "a", "a"}, {0.75, 0.25, 0.25, 1.0}}};
  const RegretCurve c = regret_curve(runs, 0.75);
  ASSERT_EQ(c.mean.size(), 3u);
  EXPECT_EQ(c.runs, 2);
  // k = 1: regrets 0.5 and 0; k = 2: 0.25 and 0.5; k = 3: 0.25 and 1.0.
  EXPECT_DOUBLE_EQ(c.mean[0], 0.25);
  EXPECT_DOUBLE_EQ(c.mean[1], 0.375);
  EXPECT_DOUBLE_EQ(c.mean[2], 0.625);
  // The band is the normal 95 % interval of the mean: 1.96 * sd / sqrt(2), sd of {0.25, 1} = 0.53.
  EXPECT_NEAR(c.high[2] - c.mean[2], 1.959964 * 0.5303301 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(c.mean[2] - c.low[2], c.high[2] - c.mean[2], 1e-12);
}

TEST(RegretCurveTest, AlwaysPlayingTheBestPlayHasNoRegret) {
  const std::vector<SelectionRun> runs = {{{"a", "a"}, {0.75, 0.75}}};
  const RegretCurve c = regret_curve(runs, 0.75);
  EXPECT_DOUBLE_EQ(c.mean.back(), 0.0);
}

TEST(OffensiveEntriesTest, ThePlaysThatRequireOffenseInEveryLine) {
  const stp::plays::PlaybookParse p = stp::plays::load_playbook(
      std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/cmdragons/cmdragons.playbook");
  ASSERT_TRUE(p.playbook);
  std::vector<std::string> names;
  for (std::size_t k : offensive_entries(*p.playbook))
    names.push_back(p.playbook->entries[k].play.name);
  // The seven CMDragons offensive plays; no defense or restart play.
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(names.front(), "o1_deep_stagger");
  for (const std::string& n : names) EXPECT_NE(n.rfind("d_", 0), 0u) << n;
}

// A journal line for `team` against `opponent` (team yellow), with offensive records.
Json line(const std::string& team, const std::string& opponent, std::uint64_t seed,
          const std::vector<std::pair<std::string, std::string>>& records) {
  Json recs = Json::array();
  for (const auto& [play, result] : records) recs.push_back({{"play", play}, {"result", result}});
  Json usage = Json::array({{{"play", "o1_deep_stagger"}, {"weight", 2.0}, {"selections", 3}},
                            {{"play", "o1_points_deep"}, {"weight", 0.5}, {"selections", 1}}});
  return {
      {"yellow", team},
      {"blue", opponent},
      {"seed", seed},
      {"plays", {{"yellow", {{"records", recs}, {"usage", usage}, {"usage_half_time", usage}}}}}};
}

TEST(RegretReportTest, BaselinesComeFromTheFixedTeamsAndTheRegretFromTheAdaptiveOne) {
  RegretSetup s;
  s.team = kTeams + "cmdragons.json";
  s.opponents = {kTeams + "wall.json"};
  s.seeds = {1};
  const Result<TournamentSpec> spec = regret_spec(s);
  ASSERT_TRUE(spec.ok()) << spec.error().what();
  // adaptive_cmdragons, seven fixed<k> teams, the opponent; entries 0 and 1 are the first two
  // offensive plays (o1_deep_stagger, o1_points_deep).
  ASSERT_EQ(spec.value().teams.size(), 9u);
  EXPECT_EQ(spec.value().teams[0].name, "adaptive_cmdragons");
  EXPECT_EQ(spec.value().teams[1].name, "fixed0");
  const std::vector<Json> entries = {
      line("fixed0", "wall", 1, {{"o1_deep_stagger", "succeeded"}, {"o1_deep_stagger", "aborted"}}),
      line("fixed1", "wall", 1, {{"o1_points_deep", "aborted"}, {"d_midfield", "failed"}}),
      line("adaptive_cmdragons", "wall", 1,
           {{"o1_points_deep", "aborted"},
            {"d_midfield", "completed"},
            {"o1_deep_stagger", "succeeded"}})};
  const std::vector<OpponentRegret> r = regret_report(spec.value(), entries);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].baselines.front().play, "o1_deep_stagger");
  EXPECT_DOUBLE_EQ(r[0].baselines.front().mean_reward, (1.0 + 0.25) / 2);
  ASSERT_EQ(r[0].rules.size(), 1u);
  const RuleResult& rule = r[0].rules[0];
  // Offensive selections only (d_midfield is left out): rewards 0.25 then 1 against 0.625.
  ASSERT_EQ(rule.regret.mean.size(), 2u);
  EXPECT_DOUBLE_EQ(rule.regret.mean[0], 0.625 - 0.25);
  EXPECT_DOUBLE_EQ(rule.regret.mean[1], 2 * 0.625 - 1.25);
  EXPECT_EQ(rule.ranking.front(), "o1_deep_stagger");
  EXPECT_DOUBLE_EQ(rule.end[0].selection_percent, 75.0);
}

}  // namespace
}  // namespace arena

// Tests for the adaptation regret report (arena/batch/regret.cpp): the contextual
// regret curve of synthetic selection streams, the contextual comparator, the oracle, the rates
// and the pairing of a rule against none on constructed journals with known answers, and which
// plays count as offensive.
#include "arena/batch/regret.h"

#include <gtest/gtest.h>

#include "stp/plays/playbook.h"

namespace arena {
namespace {

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

TEST(RegretCurveTest, IsTheSumOfTheComparatorMinusTheChosenPlaysValueMeanOverRuns) {
  // Run 1: comparators 0.75, 0.75, 0.5 and chosen values 0.25, 0.75, 0.25; run 2 (one longer, the
  // curve stops at the shortest run, 3 selections): 0.75 each, chosen 0.75, 0.25, 0.25, 0.75.
  const std::vector<SelectionRun> runs = {
      {{"a", "b", "a"}, {0.25, 1.0, 0.75}, {0.75, 0.75, 0.5}, {0.25, 0.75, 0.25}, 0},
      {{"b", "b", "a", "a"}, {0, 0, 0, 0}, {0.75, 0.75, 0.75, 0.75}, {0.75, 0.25, 0.25, 0.75}, 0}};
  const RegretCurve c = regret_curve(runs);
  ASSERT_EQ(c.mean.size(), 3u);
  EXPECT_EQ(c.runs, 2);
  // k = 1: 0.5 and 0; k = 2: 0.5 and 0.5; k = 3: 0.75 and 1.0. The realised rewards do not enter.
  EXPECT_DOUBLE_EQ(c.mean[0], 0.25);
  EXPECT_DOUBLE_EQ(c.mean[1], 0.5);
  EXPECT_DOUBLE_EQ(c.mean[2], 0.875);
  // The band is the normal 95 % interval of the mean: 1.96 * sd / sqrt(2), sd of {0.75, 1}.
  EXPECT_NEAR(c.high[2] - c.mean[2], 1.959964 * 0.1767767 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(c.mean[2] - c.low[2], c.high[2] - c.mean[2], 1e-12);
}

TEST(RegretCurveTest, AlwaysChoosingTheBestApplicablePlayHasNoRegret) {
  const std::vector<SelectionRun> runs = {{{"a", "b"}, {0.0, 1.0}, {0.75, 0.5}, {0.75, 0.5}, 0}};
  const RegretCurve c = regret_curve(runs);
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

// A record of `team`'s journal line: the playbook entry, its play, the result and, when given,
// the entries that applied at its selection.
struct Rec {
  std::size_t entry;
  std::string result;
  std::vector<std::size_t> applicable;  // empty: not recorded (an old journal)
};

// A journal line for `team` against `opponent` (team yellow), with its records.
Json line(const stp::plays::Playbook& book, const std::string& team, const std::string& opponent,
          std::uint64_t seed, const std::vector<Rec>& records, int ours = 0, int theirs = 0,
          bool yellow = true) {
  Json recs = Json::array();
  for (const Rec& r : records) {
    Json j = {{"entry", r.entry}, {"play", book.entries[r.entry].play.name}, {"result", r.result}};
    if (!r.applicable.empty()) j["applicable"] = r.applicable;
    recs.push_back(j);
  }
  Json usage = Json::array({{{"play", "o1_deep_stagger"}, {"weight", 2.0}, {"selections", 3}},
                            {{"play", "o1_points_deep"}, {"weight", 0.5}, {"selections", 1}}});
  const std::string us = yellow ? "yellow" : "blue";
  return {{"yellow", yellow ? team : opponent},
          {"blue", yellow ? opponent : team},
          {"seed", seed},
          {"score", {{"yellow", yellow ? ours : theirs}, {"blue", yellow ? theirs : ours}}},
          {"plays", {{us, {{"records", recs}, {"usage", usage}, {"usage_half_time", usage}}}}}};
}

TournamentSpec spec_of(const std::string& rules, double half_s = 30.0) {
  RegretSetup s;
  s.team = kTeams + "cmdragons.json";
  s.opponents = {kTeams + "wall.json"};
  s.seeds = {1};
  for (const char* r : {"cmdragons", "none"})
    if (rules.find(r) != std::string::npos) s.rules.push_back(*stp::plays::rule_kind_from(r));
  s.match = with_half_duration(MatchConfig{}, half_s).value();
  const Result<TournamentSpec> spec = regret_spec(s);
  EXPECT_TRUE(spec.ok()) << spec.error().what();
  return spec.value();
}

const stp::plays::Playbook& book_of(const TournamentSpec& spec) {
  return *spec.teams.front().as_yellow.setup.config.playbook;
}

// The comparator is the best baseline value among the plays that applied at each selection, not
// the best play anywhere: o2_deflection_deep (entry 2) pays 1 but applies only at the third
// selection, so it sets the bar only there.
TEST(RegretReportTest, TheComparatorIsTheBestPlayAmongThoseThatApplied) {
  const TournamentSpec spec = spec_of("cmdragons");
  const stp::plays::Playbook& book = book_of(spec);
  // adaptive_cmdragons, seven fixed<k> teams, the opponent; entries 0, 1 and 2 are the first
  // three offensive plays (o1_deep_stagger, o1_points_deep, o2_deflection_deep); 7 is defensive.
  ASSERT_EQ(spec.teams.size(), 9u);
  EXPECT_EQ(spec.teams[0].name, "adaptive_cmdragons");
  EXPECT_EQ(spec.teams[1].name, "fixed0");
  const std::vector<Json> entries = {
      // Baselines, measured where each play applied: v0 = 0.625, v1 = 0.25, v2 = 1.
      line(book, "fixed0", "wall", 1, {{0, "succeeded", {0}}, {0, "aborted", {0, 7}}}),
      line(book, "fixed1", "wall", 1, {{1, "aborted", {1}}, {7, "failed", {7}}}),
      line(book, "fixed2", "wall", 1, {{2, "succeeded", {2}}, {2, "succeeded", {2}}}),
      line(book, "adaptive_cmdragons", "wall", 1,
           {{1, "aborted", {0, 1, 7}},  // b = v0 = 0.625, chose v1 = 0.25: regret 0.375
            {7, "completed", {7}},      // defensive: not an offensive selection
            {0, "succeeded", {0}},      // b = 0.625, chose it: 0 (realised 0.625 - 1)
            {2, "completed", {1, 2}},   // b = v2 = 1, chose it: 0 (realised 1 - 0.75)
            {0, "aborted", {}}})};      // no "applicable": no comparator, left out
  const RegretReport r = regret_report(spec, entries);
  ASSERT_EQ(r.opponents.size(), 1u);
  const OpponentRegret& o = r.opponents[0];
  EXPECT_EQ(o.baselines.front().play, "o2_deflection_deep");
  EXPECT_DOUBLE_EQ(o.baselines.front().mean_reward, 1.0);
  ASSERT_EQ(o.rules.size(), 1u);
  const RuleResult& rule = o.rules[0];
  ASSERT_EQ(rule.regret.mean.size(), 3u);
  EXPECT_DOUBLE_EQ(rule.regret.mean[0], 0.375);
  EXPECT_DOUBLE_EQ(rule.regret.mean[2], 0.375);  // not 3 x 1 - 2 = 1, the old comparator's
  EXPECT_EQ(rule.skipped, 1);
  EXPECT_DOUBLE_EQ(rule.regret_per_selection.mean, 0.125);
  EXPECT_DOUBLE_EQ(rule.realised_regret_per_selection.mean, (0.375 - 0.375 + 0.25) / 3);
  EXPECT_DOUBLE_EQ(rule.reward_per_selection.mean, 2.0 / 3);
  // 2 x 30 s halves: one minute; the reward per minute counts every offensive selection.
  EXPECT_DOUBLE_EQ(rule.reward_per_minute.mean, 0.25 + 1.0 + 0.75 + 0.25);
  EXPECT_DOUBLE_EQ(rule.selections.mean, 3.0);
  // The oracle plays the best applicable fixed play at every selection: (0.625 + 0.625 + 1) / 3.
  EXPECT_DOUBLE_EQ(o.oracle.reward_per_selection, 0.75);
  ASSERT_EQ(o.oracle.contexts.size(), 3u);
  for (const ApplicabilityContext& c : o.oracle.contexts) {
    EXPECT_EQ(c.selections, 1);
    if (c.plays.size() == 2 && c.plays[0] == "o1_points_deep") {
      EXPECT_EQ(c.best, "o2_deflection_deep");
    }
    if (c.plays.size() == 2 && c.plays[0] == "o1_deep_stagger") {
      EXPECT_EQ(c.best, "o1_deep_stagger");
    }
  }
  EXPECT_EQ(rule.ranking.front(), "o1_deep_stagger");
  EXPECT_DOUBLE_EQ(rule.end[0].selection_percent, 75.0);
  // regret.json has the new fields and no untested sentence.
  const Json j = to_json(r);
  EXPECT_EQ(j.at("definition"), "docs/regret.md");
  const Json& jr = j.at("opponents").at(0).at("rules").at(0);
  EXPECT_DOUBLE_EQ(jr.at("regret_per_selection").at("mean").get<double>(), 0.125);
  EXPECT_DOUBLE_EQ(j.at("opponents").at(0).at("oracle").at("reward_per_selection").get<double>(),
                   0.75);
  EXPECT_EQ(format_regret(r).find("adaptation ranks the plays"), std::string::npos);
}

// Each rule against none, paired by seed and colour: cmdragons collects 0.75 reward per minute more
// than none on every one of 8 seeds x 2 colours (16 tied differences: Wilcoxon's normal
// approximation, z = 67.5 / 17, p = 7e-5), below 5 % after Holm over the one opponent; the goal
// difference is the same, so no effect there.
TEST(RegretReportTest, ARuleAgainstNoneIsPairedBySeedAndColour) {
  const TournamentSpec spec = spec_of("cmdragons,none");
  const stp::plays::Playbook& book = book_of(spec);
  std::vector<Json> entries;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (bool yellow : {true, false}) {
      entries.push_back(line(book, "adaptive_cmdragons", "wall", seed,
                             {{0, "succeeded", {0, 1}}, {1, "aborted", {0, 1}}}, 1, 0, yellow));
      entries.push_back(line(book, "adaptive_none", "wall", seed,
                             {{0, "aborted", {0, 1}}, {1, "aborted", {0, 1}}}, 1, 0, yellow));
    }
  }
  const RegretReport r = regret_report(spec, entries);
  ASSERT_EQ(r.opponents[0].rules.size(), 2u);
  const RuleResult& cmd = r.opponents[0].rules[0];
  EXPECT_EQ(cmd.rule, "cmdragons");
  EXPECT_TRUE(r.opponents[0].rules[1].versus_none.empty());
  ASSERT_EQ(cmd.versus_none.size(), 2u);
  const VersusNone& per_minute = cmd.versus_none[0];
  EXPECT_EQ(per_minute.metric, "reward per minute");
  EXPECT_EQ(per_minute.paired.pairs, 16);
  EXPECT_DOUBLE_EQ(*per_minute.paired.mean_difference, 0.75);
  EXPECT_NEAR(per_minute.verdict.p, 2.0 * normal_cdf(-67.5 / 17.0), 1e-12);
  EXPECT_TRUE(per_minute.verdict.significant);
  EXPECT_EQ(per_minute.verdict.verdict.rfind("cmdragons beats none against wall", 0), 0u)
      << per_minute.verdict.verdict;
  EXPECT_EQ(per_minute.verdict.n, 16);
  const VersusNone& goals = cmd.versus_none[1];
  EXPECT_FALSE(goals.verdict.significant);
  EXPECT_DOUBLE_EQ(goals.verdict.p, 1.0);
}

}  // namespace
}  // namespace arena

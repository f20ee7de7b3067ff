// `arena regret` end to end (arena/cli/tournament_cli.cpp): on very short halves
// on the detections path, the command plays the adaptive teams (cmdragons and none) and one
// fixed-play baseline per offensive play against an opponent, and writes regret.json with the
// contextual regret, the rates, the oracle and every verdict with its test, statistic, p and n,
// report.html with its plots, and a JUnit summary with a case per opponent and rule besides the
// matches.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "arena/io/json_reader.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::filesystem::path kTeams =
    std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RegretCommandTest, WritesTheCurveThePageAndAJunitCasePerRule) {
  testing::TempDir dir;
  const std::filesystem::path config =
      dir.write("m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
  const std::filesystem::path out = dir.path() / "r";
  const std::filesystem::path junit = dir.path() / "r.xml";
  const auto run = testing::run_arena(
      "regret --team " + testing::quoted(kTeams / "cmdragons.json") + " --opponent " +
      testing::quoted(kTeams / "wall.json") +
      " --seeds 1 --half-s 3 --rules cmdragons,none --jobs 2 --config " + testing::quoted(config) +
      " --out " + testing::quoted(out) + " --junit " + testing::quoted(junit));
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const Json report = parse_json_file(out / "regret.json");
  ASSERT_TRUE(report.is_object());
  EXPECT_EQ(report.at("definition"), "docs/regret.md");
  ASSERT_EQ(report.at("opponents").size(), 1u);  // one opponent
  const Json& wall = report.at("opponents").at(0);
  const Json& rules = wall.at("rules");
  ASSERT_EQ(rules.size(), 2u);
  EXPECT_EQ(rules.at(0).at("rule"), "cmdragons");
  EXPECT_EQ(rules.at(1).at("rule"), "none");
  EXPECT_FALSE(wall.at("baselines").empty());
  // Every verdict has its test, statistic, p, n and sentence.
  // (A test without the data for it says so and has no p: one opponent, or the none rule.)
  const auto is_verdict = [](const Json& v) {
    for (const char* key :
         {"test", "statistic_name", "p", "n", "n_unit", "tested", "significant", "verdict"})
      if (!v.contains(key)) return false;
    if (!v.at("tested").get<bool>())
      return v.at("p").is_null() && v.at("verdict").get<std::string>().rfind("not tested", 0) == 0;
    return v.at("p").get<double>() > 0.0 && v.at("p").get<double>() <= 1.0;
  };
  EXPECT_TRUE(is_verdict(wall.at("median_play_test").at("verdict")));
  EXPECT_TRUE(is_verdict(report.at("best_play_between_opponents").at("verdict")));
  EXPECT_FALSE(report.at("best_play_between_opponents").at("verdict").at("tested"));
  ASSERT_EQ(report.at("ranking_between_opponents").size(), 2u);
  EXPECT_TRUE(is_verdict(report.at("ranking_between_opponents").at(0).at("verdict")));
  // The rules by rates, cmdragons against none paired by seed and colour, and the oracle.
  const Json& cmd = rules.at(0);
  for (const char* key : {"reward_per_minute", "goal_difference_per_match", "selections_per_match"})
    EXPECT_EQ(cmd.at(key).at("runs"), 2) << key;  // seed 1, both colours
  // Per selection only over the runs that had an offensive selection (3 s halves may have none).
  for (const char* key : {"reward_per_selection", "regret_per_selection"})
    EXPECT_LE(cmd.at(key).at("runs").get<int>(), 2) << key;
  ASSERT_EQ(cmd.at("versus_none").size(), 2u);
  EXPECT_EQ(cmd.at("versus_none").at(0).at("metric"), "reward per minute");
  EXPECT_EQ(cmd.at("versus_none").at(0).at("pairs"), 2);
  EXPECT_TRUE(is_verdict(cmd.at("versus_none").at(0).at("verdict")));
  EXPECT_TRUE(rules.at(1).at("versus_none").empty());
  EXPECT_GE(wall.at("oracle").at("reward_per_selection").get<double>(), 0.0);
  // The weights against match time, with the band over the runs.
  EXPECT_EQ(wall.at("weight_times_s").size(), 61u);
  const Json& trajectory = cmd.at("weight_trajectories").at(0);
  EXPECT_EQ(trajectory.at("mean").size(), 61u);
  EXPECT_EQ(trajectory.at("p10").size(), 61u);
  EXPECT_EQ(run.output.find("adaptation ranks the plays"), std::string::npos);
  EXPECT_NE(run.output.find("verdict: "), std::string::npos) << run.output;

  const std::string page = read_text(out / "report.html");
  EXPECT_NE(page.find("<svg"), std::string::npos);
  // Self-contained: nothing to fetch (the SVG namespace URI is a name, not a link).
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("url("), std::string::npos);
  EXPECT_NE(run.output.find("report    " + (out / "report.html").string()), std::string::npos)
      << run.output;

  const std::string xml = read_text(junit);
  EXPECT_NE(xml.find("classname=\"regret.wall\" name=\"cmdragons\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("classname=\"regret.matches\""), std::string::npos) << xml;
}

// Runs on different seeds combine into the one run over all of them (regret_journals.h): the same
// regret.json byte for byte, so a measurement grows seed by seed with the same verdicts.
class RegretCombinedRunsTest : public ::testing::Test {
 protected:
  std::string setup() const {
    return "regret --team " + testing::quoted(kTeams / "cmdragons.json") + " --opponent " +
           testing::quoted(kTeams / "wall.json") + " --half-s 3 --rules none --config " +
           testing::quoted(config_);
  }
  testing::Outcome play(const std::string& seeds, const std::string& out) const {
    return testing::run_arena(setup() + " --seeds " + seeds + " --jobs 2 --out " +
                              testing::quoted(dir_.path() / out));
  }
  testing::Outcome report(const std::string& dirs, const std::string& extra = "") const {
    return testing::run_arena(setup() + " --report " + dirs + " --out " +
                              testing::quoted(dir_.path() / "combined") + extra);
  }
  std::string at(const std::string& name) const { return (dir_.path() / name).string(); }

  testing::TempDir dir_;
  std::filesystem::path config_ = dir_.write(
      "m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
};

TEST_F(RegretCombinedRunsTest, RunsOnDifferentSeedsReportAsTheOneRunOverAllTheirSeeds) {
  for (const auto& [seeds, out] : {std::pair{"1-2", "both"}, {"1", "one"}, {"2", "two"}})
    ASSERT_EQ(play(seeds, out).exit_code, 0) << seeds;
  const auto combined = report(at("two") + "," + at("one"));
  ASSERT_EQ(combined.exit_code, 0) << combined.output;
  EXPECT_NE(combined.output.find("2 runs on seeds 1,2, 32 matches"), std::string::npos)
      << combined.output;
  const std::string one_run = read_text(dir_.path() / "both" / "regret.json");
  ASSERT_FALSE(one_run.empty());
  EXPECT_EQ(read_text(dir_.path() / "combined" / "regret.json"), one_run);
  const Json rule = parse_json_file(dir_.path() / "combined" / "regret.json")
                        .at("opponents")
                        .at(0)
                        .at("rules")
                        .at(0);
  EXPECT_EQ(rule.at("reward_per_minute").at("runs"), 4);  // 2 seeds x 2 colours
  // A seed in two folders counts once.
  const auto twice = report(at("both") + "," + at("one"));
  ASSERT_EQ(twice.exit_code, 0) << twice.output;
  EXPECT_EQ(read_text(dir_.path() / "combined" / "regret.json"), one_run);
}

TEST_F(RegretCombinedRunsTest, RefusesRunsOfAnotherSetupUnfinishedRunsAndDisagreeingSeeds) {
  ASSERT_EQ(play("1", "one").exit_code, 0);
  const auto other = testing::run_arena(
      "regret --team " + testing::quoted(kTeams / "cmdragons.json") + " --opponent " +
      testing::quoted(kTeams / "wall.json") + " --half-s 3 --rules cmdragons --config " +
      testing::quoted(config_) + " --report " + at("one") + " --out " + at("x"));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("one/results.jsonl: not a run of this setup on seeds 1"),
            std::string::npos)
      << other.output;

  const std::string journal = read_text(dir_.path() / "one" / "results.jsonl");
  std::string head;  // the header and three matches
  for (std::size_t pos = 0, lines = 0; lines < 4; ++lines) {
    const std::size_t end = journal.find('\n', pos);
    head += journal.substr(pos, end + 1 - pos);
    pos = end + 1;
  }
  std::filesystem::create_directories(dir_.path() / "cut");
  dir_.write("cut/results.jsonl", head);
  const auto cut = report(at("cut"));
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.output.find("an unfinished run: 3 of its 16 matches are there"), std::string::npos)
      << cut.output;

  std::string changed = journal;  // seed 1 again, one match with another result
  const std::size_t digest = changed.find("\"log_digest\":\"") + 14;
  changed[digest] = changed[digest] == '0' ? '1' : '0';
  std::filesystem::create_directories(dir_.path() / "changed");
  dir_.write("changed/results.jsonl", changed);
  const auto disagree = report(at("one") + "," + at("changed"));
  EXPECT_EQ(disagree.exit_code, 2);
  EXPECT_NE(disagree.output.find("with different results (log digests differ)"), std::string::npos)
      << disagree.output;

  EXPECT_EQ(report(at("none-here")).exit_code, 2);
  const auto with_seeds = report(at("one"), " --seeds 1");
  EXPECT_EQ(with_seeds.exit_code, 2);
  EXPECT_NE(with_seeds.output.find("--seeds: not with --report"), std::string::npos);
  const auto no_seeds = testing::run_arena(setup() + " --out " + at("y"));
  EXPECT_EQ(no_seeds.exit_code, 2);
  EXPECT_NE(no_seeds.output.find("--seeds: required"), std::string::npos) << no_seeds.output;
}

}  // namespace
}  // namespace arena

// Tests for parameter sweeps (arena/batch/sweep_spec.cpp, sweep.cpp, arena/cli/sweep_command.cpp):
// bad specs name the key and range, a tiny sweep runs end to end (two candidates, short halves,
// detections) with the same journal and report for one worker or two, sharded and merged, and
// after a kill and --resume, and its best config loads with `arena match`.
#include "arena/batch/sweep.h"

#include <gtest/gtest.h>

#include <fstream>

#include "arena/batch/journal.h"
#include "arena/io/team_config_json.h"
#include "arena/io/team_parameters.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::string kTeams = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/teams/";

std::string spec_text(const std::string& parameters,
                      const std::string& design = R"({"kind": "grid"})") {
  return R"({"name": "tiny", "team": ")" + kTeams + R"(cmdragons.json",
             "opponents": [")" +
         kTeams + R"(wall.json"], "seeds": [3],
             "match": {"half_s": 1, "perception": "detections",
                       "referee": {"half_time_break_s": 0.5}},
             "design": )" +
         design + R"(, "parameters": )" + parameters + "}";
}

std::string error_of(const std::string& text) {
  const Result<SweepSpec> r = parse_sweep_spec(text, "s.json", ".");
  return r.ok() ? "(no error)" : r.error().what();
}

TEST(SweepSpecTest, BadSpecsNameTheKeyAndTheRange) {
  EXPECT_EQ(error_of(spec_text(R"({"navigation.max_speed_mps": {"values": [1.5, 11]}})")),
            "s.json: key 'parameters.navigation.max_speed_mps.values[1]': must be in (0, 10], got "
            "11 (the range of navigation.max_speed_mps)");
  EXPECT_EQ(error_of(spec_text(R"({"navigation.top_speed": {"values": [1]}})")),
            "s.json: key 'parameters.navigation.top_speed': not a team parameter "
            "(docs/team-config.md lists them)");
  EXPECT_PRED2(testing::contains,
               error_of(spec_text(R"({"skills.pivot_rad": {"values": [0.3]}})",
                                  R"({"kind": "latin_hypercube", "samples": 4})")),
               "key 'parameters.skills.pivot_rad.values': a latin_hypercube design draws from a "
               "range");
  EXPECT_EQ(error_of(spec_text(R"({"skills.pivot_rad": {"from": 0.5, "to": 0.2, "steps": 3}})")),
            "s.json: key 'parameters.skills.pivot_rad.to': must be above 'from' (0.5)");
  EXPECT_PRED2(testing::contains,
               error_of(spec_text(R"({"skills.pivot_rad": {"from": 0.2, "to": 0.5, "steps": 1}})")),
               "key 'parameters.skills.pivot_rad.steps': must be in [2, 1000], got 1");
  EXPECT_PRED2(testing::contains,
               error_of(spec_text(R"({"skills.pivot_rad": {"from": 0.2, "to": 0.5}})",
                                  R"({"kind": "sobol", "samples": 4})")),
               "key 'design.kind': expected grid, random or latin_hypercube, got \"sobol\"");
  EXPECT_PRED2(testing::contains, error_of(spec_text("{}")),
               "key 'parameters': name at least one parameter to sweep");
  // A grid of evenly spaced values, both ends included.
  const Result<SweepSpec> ok = parse_sweep_spec(
      spec_text(R"({"skills.pivot_rad": {"from": 0.2, "to": 0.5, "steps": 4}})"), "s.json", ".");
  ASSERT_TRUE(ok.ok()) << ok.error().what();
  EXPECT_EQ(ok.value().axes.at(0).values.size(), 4u);
  EXPECT_EQ(ok.value().axes.at(0).values, (std::vector<double>{0.2, 0.3, 0.4, 0.5}));
}

TEST(SweepSpecTest, ACandidateThatBreaksAHysteresisPairIsRefused) {
  const Result<SweepSpec> spec = parse_sweep_spec(
      spec_text(R"({"predicates.possession.enter_m": {"values": [0.1, 0.25]}})"), "s.json", ".");
  ASSERT_TRUE(spec.ok()) << spec.error().what();
  const Result<SweepPlan> plan = plan_sweep(spec.value(), "out");
  ASSERT_FALSE(plan.ok());
  EXPECT_EQ(std::string(plan.error().what()),
            "s.json: candidate c02 (predicates.possession.enter_m = 0.25): "
            "predicates.possession.enter_m: must not exceed predicates.possession.leave_m (0.2; "
            "the pair is a hysteresis), got 0.25");
}

TEST(SweepSpecTest, TheShippedExampleIsAGridOfNineCandidatesAgainstTwoOpponents) {
  const Result<SweepSpec> spec = load_sweep_spec(std::filesystem::path(STP_ARENA_SOURCE_DIR) /
                                                 "playbooks/sweeps/speed_and_shot.json");
  ASSERT_TRUE(spec.ok()) << spec.error().what();
  const Result<SweepPlan> plan = plan_sweep(spec.value(), "out");
  ASSERT_TRUE(plan.ok()) << plan.error().what();
  EXPECT_EQ(plan.value().candidates.size(), 9u);
  EXPECT_EQ(plan.value().base_values, (std::vector<double>{2.0, 0.5}));
  // The base and nine candidates against two opponents, ten seeds, both colours.
  EXPECT_EQ(match_jobs(plan.value().tournament).size(), 10u * 2 * 10 * 2);
  const Json c09 =
      candidate_team_json(plan.value(), 8, std::filesystem::path(STP_ARENA_SOURCE_DIR) / "x" / "y");
  EXPECT_EQ(c09.at("playbook"), "../../playbooks/cmdragons/cmdragons.playbook");
  EXPECT_EQ(c09.at("parameters").at("tactics.shoot.threshold"), 0.7);
}

std::vector<std::string> journal_lines(const std::filesystem::path& dir) {
  std::ifstream in(journal_path(dir));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    Json j = Json::parse(line);
    j.erase("wall");
    lines.push_back(j.dump());
  }
  return lines;
}

class SweepRunTest : public ::testing::Test {
 protected:
  static std::string tiny() {
    return spec_text(R"({"navigation.max_speed_mps": {"values": [1.2, 2.5]}})");
  }
};

TEST_F(SweepRunTest, ATinySweepIsTheSameWithOneOrTwoWorkersAndItsBestConfigPlays) {
  testing::TempDir dir;
  const std::filesystem::path spec = dir.write("tiny.json", tiny());
  const auto one = testing::run_arena("sweep " + testing::quoted(spec) + " --jobs 1 --out " +
                                      testing::quoted(dir.path() / "one"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto two = testing::run_arena("sweep " + testing::quoted(spec) + " --jobs 2 --out " +
                                      testing::quoted(dir.path() / "two"));
  ASSERT_EQ(two.exit_code, 0) << two.output;
  // The base and two candidates, one opponent, one seed, both colours.
  const std::vector<std::string> lines = journal_lines(dir.path() / "one");
  ASSERT_EQ(lines.size(), 1u + 6);
  EXPECT_EQ(journal_lines(dir.path() / "two"), lines);
  const std::string report = testing::read_file(dir.path() / "one" / "sweep.json");
  EXPECT_EQ(testing::read_file(dir.path() / "two" / "sweep.json"), report);

  const Json r = Json::parse(report);
  ASSERT_EQ(r.at("candidates").size(), 2u);
  for (const Json& c : r.at("candidates")) {
    EXPECT_EQ(c.at("pairs"), 2) << c.dump();
    EXPECT_TRUE(c.at("values").contains("navigation.max_speed_mps"));
    EXPECT_TRUE(c.contains("wilcoxon_p_holm"));
  }
  EXPECT_EQ(r.at("quality_rankings").size(), 4u);
  EXPECT_PRED2(testing::contains, one.output, "p(Holm)");
  const std::string html = testing::read_file(dir.path() / "one" / "report.html");
  EXPECT_PRED2(testing::contains, html, "Response to navigation.max_speed_mps");
  EXPECT_PRED2(testing::contains, html, "<svg");

  // The candidates' files are what the matches played; the best config loads and plays.
  const Result<stp::TeamConfig> c02 =
      load_team_config(dir.path() / "one" / "candidates" / "c02.json", sim::WorldConfig{});
  ASSERT_TRUE(c02.ok()) << c02.error().what();
  EXPECT_EQ(c02.value().navigation.limits.max_speed_mps, 2.5);
  ASSERT_TRUE(c02.value().playbook.has_value());
  const std::filesystem::path best = dir.path() / "one" / "best_team.json";
  const Result<stp::TeamConfig> loaded = load_team_config(best, sim::WorldConfig{});
  ASSERT_TRUE(loaded.ok()) << loaded.error().what();
  const std::string best_name = r.at("best").get<std::string>();
  const double expected = best_name == "c01" ? 1.2 : best_name == "c02" ? 2.5 : 2.0;
  EXPECT_EQ(loaded.value().navigation.limits.max_speed_mps, expected) << best_name;
  const std::filesystem::path m = dir.write("m.json", R"({"perception": "detections"})");
  const auto match =
      testing::run_arena("match --yellow " + testing::quoted(best) + " --blue " +
                         testing::quoted(kTeams + "wall.json") + " --half-s 0.5 --config " +
                         testing::quoted(m) + " --out " + testing::quoted(dir.path() / "m"));
  EXPECT_EQ(match.exit_code, 0) << match.output;

  // Shards merged, then resumed in the merged folder: the same report.
  for (const char* k : {"1", "2"}) {
    const auto shard = testing::run_arena("sweep " + testing::quoted(spec) + " --jobs 1 --shard " +
                                          k + "/2 --out " + testing::quoted(dir.path() / k));
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
  }
  const auto merged = testing::run_arena("merge " + testing::quoted(dir.path() / "1") + " " +
                                         testing::quoted(dir.path() / "2") + " --out " +
                                         testing::quoted(dir.path() / "merged"));
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const auto resumed = testing::run_arena("sweep " + testing::quoted(spec) + " --resume --out " +
                                          testing::quoted(dir.path() / "merged"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(testing::read_file(dir.path() / "merged" / "sweep.json"), report);
}

TEST_F(SweepRunTest, InterruptedAndResumedGivesTheUninterruptedSweep) {
  testing::TempDir dir;
  const std::filesystem::path spec = dir.write("tiny.json", tiny());
  const std::string base = "sweep " + testing::quoted(spec) + " --jobs 2 --out ";
  const auto whole = testing::run_arena(base + testing::quoted(dir.path() / "whole"));
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  // A run killed after its third match: the journal's header, three lines and a torn fourth
  // (tournament_test kills real runs at several moments; the journal is the same either way).
  const std::filesystem::path out = dir.path() / "killed";
  std::filesystem::create_directories(out);
  {
    std::ifstream in(journal_path(dir.path() / "whole"));
    std::ofstream cut(journal_path(out), std::ios::binary);
    std::string line;
    for (int i = 0; i < 4 && std::getline(in, line); ++i) cut << line << "\n";
    std::getline(in, line);
    cut << line.substr(0, line.size() / 2);
  }
  const auto refused = testing::run_arena(base + testing::quoted(out));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_PRED2(testing::contains, refused.output, "already exists");
  const auto resumed = testing::run_arena(base + testing::quoted(out) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_PRED2(testing::contains, resumed.output, "3 played now, 3 already in the journal");
  EXPECT_EQ(journal_lines(out), journal_lines(dir.path() / "whole"));
  EXPECT_EQ(testing::read_file(out / "sweep.json"),
            testing::read_file(dir.path() / "whole" / "sweep.json"));
}

TEST(SweepCommandTest, ABadSpecExitsWith2AndTheParametersList) {
  testing::TempDir dir;
  const std::filesystem::path spec =
      dir.write("bad.json", spec_text(R"({"navigation.max_speed_mps": {"values": [0]}})"));
  const auto bad = testing::run_arena("sweep " + testing::quoted(spec) + " --out " +
                                      testing::quoted(dir.path() / "o"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_PRED2(testing::contains, bad.output,
               "bad.json: key 'parameters.navigation.max_speed_mps.values[0]': must be in (0, 10]");
  const auto list = testing::run_arena("sweep --list-parameters");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_EQ(list.output, parameters_markdown());
}

}  // namespace
}  // namespace arena

// Tests for the team config's "parameters" (arena/io/team_parameters.cpp): keys read into the
// config structs, unknown keys and out-of-range values refused with the file, key and range
// (exit 2 from the command line), hysteresis pairs kept in order, the default config printing
// as before, docs/team-config.md listing exactly the table, and a changed parameter really
// changing what a team does while a parameter set to its default changes nothing.
#include "arena/io/team_parameters.h"

#include <gtest/gtest.h>

#include "arena/io/team_config_json.h"
#include "arena/run/scenario.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

Result<stp::TeamConfig> parse(const std::string& text) {
  try {
    const Json json = parse_json_text(text, "team.json");
    JsonReader reader(json, "team.json");
    return read_team_config(reader, sim::WorldConfig{});
  } catch (const InputError& e) {
    return e;
  }
}

std::string error_of(const std::string& text) {
  const Result<stp::TeamConfig> r = parse(text);
  return r.ok() ? "(no error)" : r.error().what();
}

TEST(TeamParametersTest, KeysSetTheirFieldsOfSkillsTacticsPredicatesAndNavigation) {
  const Result<stp::TeamConfig> r = parse(R"({"parameters": {
      "navigation.max_speed_mps": 1.5, "skills.approach_speed_mps": 0.6,
      "tactics.goalie.distance_m": 0.2, "tactics.shoot.threshold": 0.4,
      "predicates.possession.enter_m": 0.12, "predicates.hold_s": 0.3,
      "navigation.errt.step_m": 0.2, "control.lookahead_s": 0.03}})");
  ASSERT_TRUE(r.ok()) << r.error().what();
  const stp::TeamConfig& c = r.value();
  EXPECT_EQ(c.navigation.limits.max_speed_mps, 1.5);
  EXPECT_EQ(c.skills.approach_speed_mps, 0.6);
  EXPECT_EQ(c.plays.executor.tactics.goalie.distance_m, 0.2);
  EXPECT_EQ(c.plays.executor.tactics.shoot.threshold, 0.4);
  EXPECT_EQ(c.predicates.possession.enter_m, 0.12);
  EXPECT_EQ(c.predicates.hold_s, 0.3);
  EXPECT_EQ(c.navigation.errt.step_m, 0.2);
  EXPECT_EQ(c.control_lookahead_s, 0.03);
  // The canonical form keeps the changed ones only, and reads back to the same config.
  const Json j = to_json(c);
  EXPECT_EQ(j.at("parameters").size(), 8u);
  const Result<stp::TeamConfig> again = parse(j.dump());
  ASSERT_TRUE(again.ok()) << again.error().what();
  EXPECT_TRUE(same_team_config(c, again.value()));
  stp::TeamConfig plain;
  plain.acts = true;
  EXPECT_FALSE(same_team_config(c, plain));
}

TEST(TeamParametersTest, TheDefaultConfigPrintsAsBeforeAndEveryDefaultIsInItsRange) {
  const stp::TeamConfig defaults;
  EXPECT_TRUE(parameters_json(defaults).empty());
  EXPECT_FALSE(to_json(defaults).contains("parameters"));
  EXPECT_FALSE(check_parameter_order(defaults).has_value());
  EXPECT_GE(team_parameters().size(), 40u);
  for (const TeamParameter& p : team_parameters()) {
    EXPECT_TRUE(p.range.contains(parameter_default(p))) << p.key;
    EXPECT_EQ(find_team_parameter(p.key), &p) << p.key << " is listed twice";
    EXPECT_FALSE(p.unit.empty()) << p.key;
  }
}

TEST(TeamParametersTest, UnknownKeysAndValuesOutOfRangeNameTheFileKeyAndRange) {
  EXPECT_EQ(error_of(R"({"parameters": {"navigation.max_speed_mps": 12}})"),
            "team.json: key 'parameters.navigation.max_speed_mps': must be in (0, 10], got 12 "
            "(m/s)");
  EXPECT_EQ(error_of(R"({"parameters": {"tactics.shoot.threshold": -0.1}})"),
            "team.json: key 'parameters.tactics.shoot.threshold': must be in [0, 1], got -0.1");
  EXPECT_PRED2(testing::contains, error_of(R"({"parameters": {"navigation.max_sped_mps": 1}})"),
               "team.json: key 'parameters.navigation.max_sped_mps': unknown key");
  EXPECT_PRED2(testing::contains, error_of(R"({"parameters": {"skills.pivot_rad": "fast"}})"),
               "team.json: key 'parameters.skills.pivot_rad'");
  EXPECT_PRED2(testing::contains, error_of(R"({"parameters": 3})"), "key 'parameters'");
  EXPECT_EQ(error_of(R"({"parameters": {"predicates.possession.enter_m": 0.3}})"),
            "team.json: key 'parameters.predicates.possession.enter_m': must not exceed "
            "predicates.possession.leave_m (0.2; the pair is a hysteresis), got 0.3");
  // Both ends of a pair moved together are fine.
  EXPECT_TRUE(
      parse(
          R"({"parameters": {"predicates.possession.enter_m": 0.3, "predicates.possession.leave_m": 0.4}})")
          .ok());
}

TEST(TeamParametersTest, TheCommandLineRefusesABadParameterWithExitCode2) {
  testing::TempDir dir;
  const std::filesystem::path team =
      dir.write("fast.json", R"({"parameters": {"navigation.max_speed_mps": 0}})");
  const auto run = testing::run_arena("match --yellow " + testing::quoted(team) + " --blue " +
                                      testing::quoted(team) + " --half-s 1 --out " +
                                      testing::quoted(dir.path() / "m"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_PRED2(testing::contains, run.output,
               "fast.json: key 'parameters.navigation.max_speed_mps': must be in (0, 10], got 0");
}

TEST(TeamParametersTest, TheDocumentListsExactlyTheTable) {
  const std::string doc =
      testing::read_file(std::filesystem::path(STP_ARENA_SOURCE_DIR) / "docs" / "team-config.md");
  const std::string begin = "<!-- parameters: begin (arena sweep --list-parameters) -->\n";
  const std::string end = "<!-- parameters: end -->";
  const std::size_t from = doc.find(begin);
  const std::size_t to = doc.find(end);
  ASSERT_NE(from, std::string::npos) << "docs/team-config.md lacks the marker " << begin;
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(doc.substr(from + begin.size(), to - from - begin.size()), parameters_markdown())
      << "regenerate the table with `arena sweep --list-parameters`";
}

// The frame lines (the log without its header, which prints the team config) of a short
// scenario in which yellow's robot 1 drives across the field and robot 0 keeps goal, with
// `parameters` in yellow's team config.
std::string frames_with(const std::string& parameters) {
  const Result<Scenario> s = parse_scenario(
      R"({"name": "tuned", "duration_s": 1.5,
          "config": {"perception": "detections", "radio": {"loss_rate": 0}},
          "ball": {"x": -0.9, "y": 0.3},
          "robots": [{"team": "yellow", "id": 0, "x": -1.2, "y": 0, "theta": 0},
                     {"team": "yellow", "id": 1, "x": -0.5, "y": 0, "theta": 0}],
          "teams": {"yellow": {"goalie": 0, "tactics": {"1": "position {900 300} 0"},
                               "parameters": )" +
          parameters + "}}}",
      "tuned.json");
  EXPECT_TRUE(s.ok()) << s.error().what();
  if (!s.ok()) return "";
  StringLogSink sink;
  run_scenario(s.value(), 1, sink);
  const std::string log = sink.text();
  return log.substr(log.find('\n') + 1);
}

TEST(TeamParametersTest, AChangedParameterChangesBehaviourAndADefaultOneChangesNothing) {
  const std::string plain = frames_with("{}");
  EXPECT_EQ(frames_with(R"({"navigation.max_speed_mps": 2.0, "tactics.goalie.distance_m": 0.11})"),
            plain)
      << "parameters at their defaults must reproduce the default behaviour exactly";
  EXPECT_NE(frames_with(R"({"navigation.max_speed_mps": 1.0})"), plain);
  EXPECT_NE(frames_with(R"({"tactics.goalie.distance_m": 0.3})"), plain);
}

}  // namespace
}  // namespace arena

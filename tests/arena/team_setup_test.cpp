// A scenario's "teams" values (arena/io/team_setup.h): "none", "idle", a team config file relative
// to the scenario's folder, or the same config inline, which set up the same team; errors name the
// scenario key and the path, or the team config file and its key; the log header writes the
// canonical config; the team plays with the match config's marker patterns.
#include "arena/io/team_setup.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "arena/io/team_config_json.h"
#include "arena/run/perceiving_team.h"
#include "arena/run/scenario.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::TempDir;
using sim::wire::TeamColour;

constexpr std::string_view kTeamConfig =
    R"({"goalie": 0, "tactics": {"1": "shoot A",
        "2": "defend_line {-1400 1150} {-1400 -1150} 1100 1400"}})";

std::string scenario_with_teams(const std::string& teams) {
  return R"({"name": "teams", "duration_s": 1, "teams": )" + teams + "}";
}

// DIR/scenarios/s.json with the given teams value, and DIR/teams/t.json.
struct Files {
  TempDir dir;
  std::filesystem::path scenario;
  std::filesystem::path team;

  explicit Files(const std::string& teams) {
    std::filesystem::create_directories(dir.path() / "scenarios");
    std::filesystem::create_directories(dir.path() / "teams");
    scenario = dir.write("scenarios/s.json", scenario_with_teams(teams));
    team = dir.write("teams/t.json", kTeamConfig);
  }
};

std::string error_of(const Result<Scenario>& r) {
  return r.ok() ? "" : r.error().what();
}

TEST(TeamSetupTest, AFileRelativeToTheScenarioAndTheSameObjectInlineAreOneTeam) {
  const Files files(R"({"yellow": "../teams/t.json"})");
  const Result<Scenario> from_file = load_scenario(files.scenario);
  ASSERT_TRUE(from_file.ok()) << error_of(from_file);
  const TeamSetup& a = from_file.value().teams.yellow;
  EXPECT_EQ(a.kind, TeamSetup::Kind::kStp);
  EXPECT_TRUE(a.acts());
  EXPECT_EQ(a.source, (files.dir.path() / "teams" / "t.json").lexically_normal().string());

  const Result<Scenario> inline_object = parse_scenario(
      scenario_with_teams(R"({"yellow": )" + std::string(kTeamConfig) + "}"), "inline.json");
  ASSERT_TRUE(inline_object.ok()) << error_of(inline_object);
  const TeamSetup& b = inline_object.value().teams.yellow;
  EXPECT_EQ(b.source, "");
  EXPECT_TRUE(same_team_config(a.config, b.config));
  EXPECT_EQ(a, b);
  EXPECT_EQ(to_json(a), to_json(b));
  ASSERT_EQ(a.config.tactics.size(), 2u);
  EXPECT_EQ(a.config.tactics[0].robot_id, 1);
  EXPECT_EQ(a.config.tactics[1].spec.name, "defend_line");
  EXPECT_EQ(from_file.value().teams.blue.kind, TeamSetup::Kind::kNone);
}

TEST(TeamSetupTest, AMissingFileNamesTheScenarioKeyAndThePath) {
  const Files files(R"({"blue": "absent.json"})");
  const std::string expected_path =
      (files.dir.path() / "scenarios" / "absent.json").lexically_normal().string();
  EXPECT_EQ(error_of(load_scenario(files.scenario)),
            files.scenario.string() + ": key 'teams.blue': cannot open team config file '" +
                expected_path +
                "' (expected \"none\", \"idle\", a team config file or a team config object)");
}

TEST(TeamSetupTest, AnErrorInTheFileNamesTheFileAndItsKey) {
  const Files files(R"({"yellow": "../teams/bad.json"})");
  const auto bad = files.dir.write("teams/bad.json", R"({"tactics": {"0": "shoot A"}})");
  EXPECT_EQ(error_of(load_scenario(files.scenario)),
            bad.lexically_normal().string() +
                ": key 'tactics.0': robot 0 is the goalie (key 'goalie') and runs \"goalie\", got "
                "\"shoot A\" (make another robot the goalie, or none with null)");
}

TEST(TeamSetupTest, AnInlineErrorNamesTheScenarioKeyPath) {
  EXPECT_EQ(error_of(parse_scenario(
                scenario_with_teams(R"({"yellow": {"tactics": {"9": "stop"}}})"), "test.json")),
            "test.json: key 'teams.yellow.tactics.9': robot id must be in [0, 4] "
            "(config.robots_per_team = 5), got 9");
  // The scenario's own config sets the rules the team config is checked against.
  EXPECT_EQ(error_of(parse_scenario(
                R"({"name": "t", "duration_s": 1, "config": {"referee": {"goalie_id_blue": 2}},
                    "teams": {"blue": {"goalie": 1}}})",
                "test.json")),
            "test.json: key 'teams.blue.goalie': robot 1 cannot be blue's goalie: the referee "
            "takes robot 2 for it (config.referee.goalie_id_blue)");
}

TEST(TeamSetupTest, OtherValuesAreRejected) {
  EXPECT_EQ(error_of(parse_scenario(scenario_with_teams(R"({"blue": 1})"), "t.json")),
            "t.json: key 'teams.blue': expected \"none\", \"idle\", a team config file or a team "
            "config object, got integer 1");
}

TEST(TeamSetupTest, ToJsonIsTheNameOrTheCanonicalConfig) {
  EXPECT_EQ(to_json(TeamSetup{}), "none");
  EXPECT_EQ(to_json(TeamSetup{TeamSetup::Kind::kIdle, {}, ""}), "idle");
  const Result<Scenario> s = parse_scenario(
      scenario_with_teams(R"({"yellow": {"goalie": null, "tactics": {"0": "SHOOT a"}}})"),
      "t.json");
  ASSERT_TRUE(s.ok()) << error_of(s);
  EXPECT_EQ(to_json(s.value().teams.yellow).dump(), R"({"goalie":null,"tactics":{"0":"shoot A"}})");
}

TEST(TeamSetupTest, TheTeamPlaysWithTheMatchConfigsMarkerPatterns) {
  sim::WorldConfig world;
  sim::wire::PatternSet& blue = world.camera.patterns[sim::wire::index(TeamColour::kBlue)];
  blue.centre_radius_m = 0.03;  // differs from the default pattern set
  const Result<Scenario> s =
      parse_scenario(scenario_with_teams(R"({"blue": {"goalie": 0}})"), "t.json");
  ASSERT_TRUE(s.ok()) << error_of(s);
  const stp::TeamConfig acting = team_config_for(s.value().teams.blue, world, TeamColour::kBlue);
  EXPECT_TRUE(acting.acts);
  EXPECT_EQ(acting.goalie_id, 0);
  EXPECT_EQ(acting.vision.pattern.centre_radius_m, 0.03);
  const stp::TeamConfig idle = idle_team_config(world, TeamColour::kBlue);
  EXPECT_FALSE(idle.acts);
  EXPECT_EQ(idle.vision.pattern.centre_radius_m, 0.03);
}

}  // namespace
}  // namespace arena

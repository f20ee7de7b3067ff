// Team configs (arena/io/team_config_json.h): the goalie and pinned tactic lines are read into a
// stp::TeamConfig that acts, in robot id order; every bad input is an InputError with the exact
// message naming the file and key (and the column of a bad tactic line); the canonical JSON
// reads back to the same config.
#include "arena/io/team_config_json.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "stp/plays/adaptation_rule.h"
#include "stp/plays/language/tactic_line.h"

namespace arena {
namespace {

using sim::wire::TeamColour;

stp::TeamConfig read(std::string_view text, const sim::WorldConfig& world = {},
                     std::optional<TeamColour> colour = std::nullopt) {
  const Json json = parse_json_text(text, "team.json");
  JsonReader reader(json, "team.json");
  return read_team_config(reader, world, colour);
}

std::string error_of(std::string_view text, const sim::WorldConfig& world = {},
                     std::optional<TeamColour> colour = std::nullopt) {
  try {
    read(text, world, colour);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr std::string_view kPaperLines = R"({"goalie": 0, "tactics": {
  "2": "defend_line {-1400 1150} {-1400 -1150} 1100 1400",
  "1": "shoot A",
  "0": "goalie"}})";

TEST(TeamConfigJsonTest, ReadsGoalieAndPinnedTacticsInIdOrder) {
  const stp::TeamConfig c = read(kPaperLines);
  EXPECT_TRUE(c.acts);
  EXPECT_EQ(c.goalie_id, 0);
  ASSERT_EQ(c.tactics.size(), 3u);
  EXPECT_EQ(c.tactics[0].robot_id, 0);
  EXPECT_EQ(c.tactics[0].spec.name, "goalie");
  EXPECT_EQ(c.tactics[1].robot_id, 1);
  EXPECT_EQ(c.tactics[1].spec.name, "shoot");
  EXPECT_EQ(c.tactics[2].robot_id, 2);
  const stp::tactics::TacticSpec& line = c.tactics[2].spec;
  EXPECT_EQ(line.name, "defend_line");
  ASSERT_EQ(line.params.size(), 4u);
  // Millimetres in the file, metres in the config.
  const auto& a = std::get<stp::tactics::Coordinate>(line.params[0]);
  EXPECT_EQ(a.origin, stp::tactics::Coordinate::Origin::kAbsolute);
  EXPECT_DOUBLE_EQ(a.offset_m.x, -1.4);
  EXPECT_DOUBLE_EQ(a.offset_m.y, 1.15);
  EXPECT_DOUBLE_EQ(std::get<double>(line.params[2]), 1.1);
  EXPECT_DOUBLE_EQ(std::get<double>(line.params[3]), 1.4);
}

TEST(TeamConfigJsonTest, EmptyObjectHasGoalieZeroAndNoPinnedTactics) {
  const stp::TeamConfig c = read("{}");
  EXPECT_TRUE(c.acts);
  EXPECT_EQ(c.goalie_id, 0);
  EXPECT_TRUE(c.tactics.empty());
}

TEST(TeamConfigJsonTest, NullGoalieFreesRobotZeroForAnyTactic) {
  const stp::TeamConfig c = read(R"({"goalie": null, "tactics": {"0": "shoot A"}})");
  EXPECT_EQ(c.goalie_id, std::nullopt);
  ASSERT_EQ(c.tactics.size(), 1u);
  EXPECT_EQ(c.tactics[0].spec.name, "shoot");
  EXPECT_EQ(read(R"({"goalie": 3, "tactics": {"3": "goalie", "0": "stop"}})").goalie_id, 3);
}

TEST(TeamConfigJsonTest, UnknownKeysAreRejectedWithTheKnownOnes) {
  EXPECT_EQ(error_of(R"({"goalie": 0, "playbok": "x.playbook"})"),
            "team.json: key 'playbok': unknown key (expected one of: goalie, tactics, playbook, "
            "adaptation, parameters)");
}

TEST(TeamConfigJsonTest, PlaybookAndAdaptationRule) {
  const std::string book = std::string(STP_ARENA_SOURCE_DIR) + "/playbooks/paper/paper.playbook";
  const stp::TeamConfig c =
      read(R"({"playbook": ")" + book + R"(", "adaptation": {"rule": "exp3", "gamma": 0.1}})");
  ASSERT_TRUE(c.playbook.has_value());
  EXPECT_EQ(c.playbook->entries.size(), 3u);
  EXPECT_EQ(c.plays.adaptation.rule, stp::plays::RuleKind::kExp3);
  EXPECT_EQ(c.plays.adaptation.exp3.gamma, 0.1);
  EXPECT_EQ(error_of(R"({"adaptation": {"rule": "exp4"}})"),
            "team.json: key 'adaptation.rule': expected one of " + stp::plays::rule_kind_names() +
                ", got \"exp4\"");
  EXPECT_EQ(error_of(R"({"adaptation": {"rule": "exp3", "eta": 1}})").substr(0, 36),
            "team.json: key 'adaptation.eta': unk");
  EXPECT_EQ(error_of(R"({"playbook": "missing.playbook"})"),
            "team.json: key 'playbook': missing.playbook: cannot read the file");
  EXPECT_EQ(error_of(R"({"playbook": "."})"),
            "team.json: key 'playbook': .: cannot read the file: is a directory");
}

TEST(TeamConfigJsonTest, RobotIdKeysMustBeIdsOfTheMatch) {
  EXPECT_EQ(error_of(R"({"tactics": {"5": "stop"}})"),
            "team.json: key 'tactics.5': robot id must be in [0, 4] (config.robots_per_team = 5), "
            "got 5");
  EXPECT_EQ(error_of(R"({"tactics": {"one": "stop"}})"),
            "team.json: key 'tactics.one': expected a robot id in [0, 4] "
            "(config.robots_per_team = 5) as the key");
  EXPECT_EQ(error_of(R"({"tactics": {"01": "stop"}})"),
            "team.json: key 'tactics.01': expected a robot id in [0, 4] "
            "(config.robots_per_team = 5) as the key");
  sim::WorldConfig three;
  three.robots_per_team = 3;
  EXPECT_EQ(error_of(R"({"tactics": {"3": "stop"}})", three),
            "team.json: key 'tactics.3': robot id must be in [0, 2] (config.robots_per_team = 3), "
            "got 3");
}

TEST(TeamConfigJsonTest, WrongTypesNameTheKey) {
  EXPECT_EQ(error_of(R"({"tactics": ["shoot A"]})"),
            "team.json: key 'tactics': expected an object from robot id to tactic line, got array");
  EXPECT_EQ(error_of(R"({"tactics": {"1": 3}})"),
            "team.json: key 'tactics.1': expected a tactic line (a string), got integer 3");
  EXPECT_EQ(error_of(R"({"goalie": "0"})"),
            "team.json: key 'goalie': expected a robot id or null, got string \"0\"");
  EXPECT_EQ(error_of(R"({"goalie": 1.0})"),
            "team.json: key 'goalie': expected a robot id or null, got number 1");
  EXPECT_EQ(error_of(R"({"goalie": 5})"),
            "team.json: key 'goalie': robot id must be in [0, 4] (config.robots_per_team = 5), "
            "got 5");
  EXPECT_EQ(error_of(R"({"goalie": -1})"),
            "team.json: key 'goalie': robot id must be in [0, 4] (config.robots_per_team = 5), "
            "got -1");
}

TEST(TeamConfigJsonTest, BadTacticLineGivesTheParsersColumnAndMessage) {
  // "defend_line {-1400 1150} {-1400 x} 1100 1400": the 'x' is the 33rd character.
  const std::string line = "defend_line {-1400 1150} {-1400 x} 1100 1400";
  const stp::plays::TacticParse parse = stp::plays::parse_tactic_line(line);
  ASSERT_TRUE(parse.error.has_value());
  EXPECT_EQ(parse.error->column, 33);
  EXPECT_EQ(error_of(R"({"tactics": {"2": ")" + line + R"("}})"),
            "team.json: key 'tactics.2': column 33: " + parse.error->message);
  EXPECT_EQ(error_of(R"({"tactics": {"1": "shot A"}})")
                .rfind("team.json: key 'tactics.1': column 1: unknown tactic 'shot'", 0),
            0u);
}

TEST(TeamConfigJsonTest, TheGoaliesIdMayOnlyBePinnedToGoalie) {
  EXPECT_EQ(error_of(R"({"tactics": {"0": "shoot A"}})"),
            "team.json: key 'tactics.0': robot 0 is the goalie (key 'goalie') and runs "
            "\"goalie\", got \"shoot A\" (make another robot the goalie, or none with null)");
  EXPECT_EQ(error_of(R"({"goalie": 2, "tactics": {"2": "stop"}})"),
            "team.json: key 'tactics.2': robot 2 is the goalie (key 'goalie') and runs "
            "\"goalie\", got \"stop\" (make another robot the goalie, or none with null)");
}

TEST(TeamConfigJsonTest, RoleNumbersMustNameAnotherRobotOfTheMatch) {
  EXPECT_EQ(read(R"({"tactics": {"1": "pass 2", "3": "shoot D 1"}})").tactics.size(), 2u);
  EXPECT_EQ(error_of(R"({"tactics": {"1": "pass 7"}})"),
            "team.json: key 'tactics.1': role 7 names no robot: role numbers are robot ids in "
            "[0, 4] (config.robots_per_team = 5)");
  EXPECT_EQ(error_of(R"({"tactics": {"1": "shoot D 1"}})"),
            "team.json: key 'tactics.1': role 1 is robot 1 itself");
}

TEST(TeamConfigJsonTest, ForAColourTheGoalieMustBeTheRefereesGoalie) {
  sim::WorldConfig world;
  world.referee.goalie_id_blue = 1;
  EXPECT_EQ(error_of(R"({"goalie": 1})", world, TeamColour::kYellow),
            "team.json: key 'goalie': robot 1 cannot be yellow's goalie: the referee takes robot "
            "0 for it (config.referee.goalie_id_yellow)");
  EXPECT_EQ(read(R"({"goalie": 1})", world, TeamColour::kBlue).goalie_id, 1);
  EXPECT_EQ(read(R"({"goalie": null})", world, TeamColour::kBlue).goalie_id, std::nullopt);
  EXPECT_EQ(read(R"({"goalie": 1})", world).goalie_id, 1) << "no colour, no referee to match";
}

TEST(TeamConfigJsonTest, CanonicalJsonReadsBackToTheSameConfig) {
  const stp::TeamConfig c = read(R"({"tactics": {"3": "mark 0 from_shot", "1": "SHOOT a",
                                                 "2": "defend_point {-1400.0 250} 0 700"}})");
  const Json j = to_json(c);
  EXPECT_EQ(j.dump(),
            R"({"goalie":0,"tactics":{"1":"shoot A","2":"defend_point {-1400 250} 0 700",)"
            R"("3":"mark 0 shot"}})");
  EXPECT_TRUE(same_team_config(read(j.dump()), c));
  EXPECT_EQ(to_json(read(R"({"goalie": null})")).dump(), R"({"goalie":null,"tactics":{}})");
}

TEST(TeamConfigJsonTest, SameTeamConfigComparesGoalieTacticsAndActs) {
  const stp::TeamConfig c = read(kPaperLines);
  stp::TeamConfig other = c;
  EXPECT_TRUE(same_team_config(c, other));
  other.goalie_id = std::nullopt;
  EXPECT_FALSE(same_team_config(c, other));
  other = c;
  other.tactics.pop_back();
  EXPECT_FALSE(same_team_config(c, other));
  other = c;
  other.acts = false;
  EXPECT_FALSE(same_team_config(c, other));
}

}  // namespace
}  // namespace arena

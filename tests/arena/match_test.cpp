// Tests for whole matches (arena/run/match.cpp): the opening formation is legal,
// a match between two shipped playbooks with adaptation runs through both halves to the end, every
// play it selected is logged when it starts and when it ends with a result, the summary's
// Tables 9 and 10 agree with the records, and the match is byte-for-byte deterministic.
#include "arena/run/match.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "arena/run/formation.h"
#include "run_arena.h"
#include "temp_dir.h"

namespace arena {
namespace {

const std::filesystem::path kTeams =
    std::filesystem::path(STP_ARENA_SOURCE_DIR) / "playbooks/teams";

TEST(FormationTest, EveryRobotStandsInItsOwnHalfClearOfTheCircleAndOfEachOther) {
  sim::WorldConfig config;
  const std::vector<RobotStart> robots = kickoff_formation(config);
  ASSERT_EQ(robots.size(), 2u * static_cast<std::size_t>(config.robots_per_team));
  const double r = config.robot.radius_m;
  for (const RobotStart& a : robots) {
    const bool yellow = a.team == sim::wire::TeamColour::kYellow;
    EXPECT_LT(yellow ? a.pos_m.x + r : -a.pos_m.x + r, 0.0) << a.id;  // wholly in its own half
    EXPECT_GT(std::hypot(a.pos_m.x, a.pos_m.y), config.field.centre_circle_radius_m + r);
    EXPECT_LT(std::abs(a.pos_m.x) + r, config.field.half_length());
    EXPECT_LT(std::abs(a.pos_m.y) + r, config.field.half_width());
    for (const RobotStart& b : robots) {
      if (&a == &b) continue;
      EXPECT_GT(std::hypot(a.pos_m.x - b.pos_m.x, a.pos_m.y - b.pos_m.y), 2 * r);
    }
  }
  // The goalie (referee's id) is on its goal line, inside its defense area.
  EXPECT_TRUE(config.field.in_defense_area(robots[0].pos_m, -1));
}

class FullMatchTest : public ::testing::Test {
 protected:
  static MatchSetup setup() {
    MatchConfig config;
    config.world.referee.half_duration_s = 8.0;
    config.world.referee.half_time_break_s = 1.0;
    MatchSetup s;
    s.config = config;
    s.yellow =
        load_match_team(kTeams / "cmdragons.json", config, sim::wire::TeamColour::kYellow).value();
    s.blue = load_match_team(kTeams / "press.json", config, sim::wire::TeamColour::kBlue).value();
    return s;
  }
  static MatchSummary play(std::string* log_text) {
    const MatchSetup s = setup();
    const Scenario scenario = match_scenario(s, 11);
    StringLogSink sink;
    MatchSummary summary = run_scenario(scenario, 11, sink);
    if (log_text) *log_text = sink.text();
    return summary;
  }
};

TEST_F(FullMatchTest, PlaysBothHalvesLogsEveryPlayWithItsOutcomeAndIsDeterministic) {
  std::string log;
  const MatchSummary a = play(&log);

  // The referee ran the whole match: both halves and the end, sides switched.
  std::vector<std::string> kinds;
  for (const sim::RefereeEvent& e : a.referee_events) kinds.push_back(e.kind);
  auto has = [&](const char* k) { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); };
  EXPECT_TRUE(has("first_half"));
  EXPECT_TRUE(has("half_time"));
  EXPECT_TRUE(has("second_half"));
  EXPECT_TRUE(has("end"));
  EXPECT_NEAR(a.rate.seconds(a.ticks), 2 * 8.0 + 1.0, 0.5);  // ends right after the end

  // Every play of both teams is in the summary with a result: the end is a break that closes
  // the last one.
  ASSERT_EQ(a.plays.size(), 2u);
  std::map<std::string, std::set<std::string>> started_in_log, ended_in_log;
  std::istringstream lines(log);
  std::string line;
  std::getline(lines, line);  // header
  int not_canonical = 0;
  while (std::getline(lines, line)) {
    const Json frame = Json::parse(line);
    // The log's streaming writer (json_writer.h) writes each line as nlohmann's dump() of its
    // values would: the digest is over these bytes.
    if (frame.dump() != line && ++not_canonical == 1) ADD_FAILURE() << "not canonical: " << line;
    for (const auto& [colour, team] : frame.at("teams").items()) {
      ASSERT_TRUE(team.contains("plays")) << "a team with a playbook reports its plays";
      const Json& p = team.at("plays");
      if (p.contains("started"))
        for (const Json& r : p.at("started")) started_in_log[colour].insert(r.at("play"));
      if (p.contains("ended")) {
        for (const Json& r : p.at("ended")) {
          ASSERT_TRUE(r.contains("result")) << r.dump();
          ended_in_log[colour].insert(r.at("play"));
        }
        EXPECT_TRUE(p.contains("weights"));
      }
    }
  }
  EXPECT_EQ(not_canonical, 0);
  for (const TeamPlaySummary& t : a.plays) {
    const std::string colour(sim::wire::to_string(t.team));
    ASSERT_FALSE(t.history.empty()) << colour;
    std::set<std::string> selected;
    int before_break = 0;
    for (const stp::plays::PlayRecord& r : t.history) {
      selected.insert(r.name);
      EXPECT_TRUE(r.result.has_value()) << colour << " " << r.name;
      if (r.start_s < 8.0) ++before_break;
    }
    EXPECT_EQ(started_in_log[colour], selected) << colour;
    EXPECT_EQ(ended_in_log[colour], selected) << colour;
    // Tables 9 and 10: the selections add up to the plays started, at half time and at the end.
    ASSERT_TRUE(t.half_time.has_value()) << colour;
    int total = 0, at_half = 0;
    for (const stp::plays::PlayUsage& u : t.end) total += u.selections;
    for (const stp::plays::PlayUsage& u : *t.half_time) at_half += u.selections;
    EXPECT_EQ(total, static_cast<int>(t.history.size()));
    EXPECT_NEAR(at_half, before_break, 1);  // the team hears 'h' a latency after the referee
  }
  EXPECT_EQ(a.plays[0].rule, "cmdragons");
  EXPECT_EQ(a.plays[1].rule, "none");

  const MatchSummary b = play(nullptr);
  EXPECT_EQ(a.log_digest, b.log_digest);
  EXPECT_EQ(a.score, b.score);
}

TEST(MatchCommandTest, BadTeamsAndHalvesAreNamedAndExitTwo) {
  testing::TempDir dir;
  const std::string good = testing::quoted(kTeams / "wall.json");
  const auto missing =
      testing::run_arena("match --yellow " + testing::quoted(dir.path() / "nope.json") +
                         " --blue " + good + " --out " + testing::quoted(dir.path() / "o"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("--yellow: "), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("nope.json"), std::string::npos) << missing.output;

  const auto half = testing::run_arena("match --yellow " + good + " --blue " + good +
                                       " --half-s -3 --out " + testing::quoted(dir.path() / "o"));
  EXPECT_EQ(half.exit_code, 2);
  EXPECT_NE(half.output.find("--half-s: must be greater than 0, got -3"), std::string::npos)
      << half.output;

  const std::filesystem::path config = dir.write("m.json", R"({"radio": {"los_rate": 0}})");
  const auto bad = testing::run_arena("match --yellow " + good + " --blue " + good + " --config " +
                                      testing::quoted(config));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("m.json: key 'radio.los_rate'"), std::string::npos) << bad.output;
}

TEST(MatchCommandTest, PrintsTheResultAndWritesLogAndSummary) {
  testing::TempDir dir;
  const std::filesystem::path config =
      dir.write("m.json", R"({"perception": "detections", "referee": {"half_time_break_s": 0.5}})");
  const auto run = testing::run_arena(
      "match --yellow " + testing::quoted(kTeams / "paper.json") + " --blue " +
      testing::quoted(kTeams / "wall.json") + " --config " + testing::quoted(config) +
      " --half-s 2 --seed 4 --out " + testing::quoted(dir.path() / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("match     paper (yellow) vs wall (blue), seed 4"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("score     yellow "), std::string::npos);
  EXPECT_NE(run.output.find("x real time"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "log.jsonl"));
  const Json summary = parse_json_file(dir.path() / "out" / "summary.json");
  EXPECT_TRUE(summary.at("plays").at("yellow").at("tables").contains("end"));
  EXPECT_EQ(summary.at("plays").at("yellow").at("rule"), "cmdragons");
  // The replay page beside the log, which the report links and the result names.
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "view.html"));
  std::ifstream report(dir.path() / "out" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(report)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("<a href=\"view.html\">view.html</a>"), std::string::npos);
  EXPECT_NE(run.output.find("view      " + (dir.path() / "out" / "view.html").string()),
            std::string::npos);
}

}  // namespace
}  // namespace arena

// Scenarios: loading (the shipped files, overrides, defaults), validation errors that name the
// file and key, and running: events at the right tick, scripted commands re-sent every control
// period, the start rule, and the number of frame lines.
#include "arena/run/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "arena/io/sha256.h"
#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;

Scenario parse_ok(std::string_view text) {
  Result<Scenario> r = parse_scenario(text, "test.json");
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return r.ok() ? r.value() : Scenario{};
}

std::string error_of(std::string_view text) {
  Result<Scenario> r = parse_scenario(text, "test.json");
  return r.ok() ? "" : r.error().what();
}

// The frame lines of a run, parsed.
std::vector<Json> run_frames(const Scenario& s, std::uint64_t seed,
                             MatchSummary* summary = nullptr) {
  StringLogSink sink;
  const MatchSummary result = run_scenario(s, seed, sink);
  if (summary) *summary = result;
  std::vector<Json> frames;
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") == "frame") frames.push_back(std::move(j));
  }
  return frames;
}

const Json& frame_at(const std::vector<Json>& frames, std::int64_t tick) {
  for (const Json& f : frames) {
    if (f.at("tick").get<std::int64_t>() == tick) return f;
  }
  ADD_FAILURE() << "no frame at tick " << tick;
  return frames.front();
}

TEST(ScenarioTest, ShippedScenariosLoad) {
  const std::filesystem::path dir = std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const Result<Scenario> r = load_scenario(entry.path());
    ASSERT_TRUE(r.ok()) << r.error().what();
    EXPECT_EQ(r.value().name, entry.path().stem().string()) << "the name names the output folder";
    EXPECT_FALSE(r.value().description.empty()) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(ScenarioTest, LoadsEveryPartAndAppliesOverrides) {
  const Scenario s = parse_ok(R"({
    "name": "all", "description": "d", "seed": 42, "duration_s": 1.5,
    "config": {"radio": {"loss_rate": 0.2}, "ball": {"roll_decel_mps2": 0.5}},
    "ball": {"x": 0.1, "y": -0.2, "vx": 1, "vy": 0},
    "robots": [{"team": "blue", "id": 3, "x": 0.5, "y": 0.5, "theta": 1.5}],
    "teams": {"yellow": "none", "blue": "idle"},
    "events": [{"t": 0.5, "robot": "blue/3", "command": {"vx": 1, "kick": 3.5, "dribble": true}},
               {"t": 1, "referee": " "},
               {"t": 1.2, "place_ball": {"x": 0, "y": 0}}]})");
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.duration_s, 1.5);
  EXPECT_EQ(s.config.radio.loss_rate, 0.2);
  EXPECT_EQ(s.config.ball.roll_decel_mps2, 0.5);
  EXPECT_EQ(s.config.radio.latency_s, sim::RadioConfig{}.latency_s);  // not named: default
  EXPECT_EQ(s.teams.yellow.kind, TeamSetup::Kind::kNone);
  EXPECT_EQ(s.teams.blue.kind, TeamSetup::Kind::kIdle);
  EXPECT_EQ(s.ball.pos_m, (sim::wire::Vec2{0.1, -0.2}));
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].team, sim::wire::TeamColour::kBlue);
  EXPECT_EQ(s.robots[0].theta_rad, 1.5);
  ASSERT_EQ(s.events.size(), 3u);
  const auto& command = std::get<RobotCommand>(s.events[0].action);
  EXPECT_EQ(command.packet.robot_id, 3);
  EXPECT_EQ(command.packet.kick_speed_mps, 3.5);
  EXPECT_TRUE(command.packet.dribble);
  EXPECT_EQ(std::get<RefereeInjection>(s.events[1].action).command,
            sim::wire::RefereeCommand::kReady);
  EXPECT_EQ(std::get<BallPlacement>(s.events[2].action).ball.pos_m, (sim::wire::Vec2{0, 0}));
}

TEST(ScenarioTest, DefaultsForOptionalKeys) {
  const Scenario s = parse_ok(R"({"name": "min", "duration_s": 1})");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_TRUE(s.robots.empty());
  EXPECT_TRUE(s.events.empty());
  EXPECT_EQ(s.config, sim::WorldConfig{});
  EXPECT_EQ(s.perception, PerceptionConfig{});
  EXPECT_EQ(s.teams.yellow, TeamSetup{});
  EXPECT_EQ(s.teams.blue.kind, TeamSetup::Kind::kNone);
}

TEST(ScenarioTest, StartIsRunningOrMatch) {
  const Result<Scenario> match =
      parse_scenario(R"({"name": "m", "duration_s": 1, "start": "match"})", "m.json");
  ASSERT_TRUE(match.ok()) << match.error().what();
  EXPECT_EQ(match.value().start, ScenarioStart::kMatch);
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1, "start": "kickoff"})"),
            "test.json: key 'start': expected \"running\" or \"match\", got \"kickoff\"");
}

TEST(ScenarioTest, BadInputNamesFileAndKey) {
  EXPECT_EQ(error_of(R"({"name": "x"})"),
            "test.json: key 'duration_s': missing (this key is required)");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1, "robts": []})"),
            "test.json: key 'robts': unknown key (expected one of: name, description, seed, "
            "duration_s, start, config, ball, robots, teams, events, expect)");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": [1]})"),
            "test.json: key 'duration_s': expected a number, got array");
  // Shorter than one tick of the scenario's own physics rate (here 240 Hz) is no scenario.
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 0.001})"),
            "test.json: key 'duration_s': must be in [1/240 s (one tick), 86400], got 0.001");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1, "config": {"radio": {"loss_rate": 2}}})"),
            "test.json: key 'config.radio.loss_rate': must be in [0, 1], got 2");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1,
                         "robots": [{"team": "yellow", "id": 5, "x": 0, "y": 0}]})"),
            "test.json: key 'robots[0].id': robot id must be in [0, 4] (config.robots_per_team = "
            "5), got 5");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1,
                         "robots": [{"team": "yellow", "id": 1, "x": 0, "y": 0},
                                    {"team": "yellow", "id": 1, "x": 1, "y": 0}]})"),
            "test.json: key 'robots[1]': yellow/1 is already listed as robots[0]");
  EXPECT_PRED2(contains, error_of(R"({"name": "x", "duration_s": 1,
                            "robots": [{"team": "blue", "id": 1, "x": 0, "y": 1.1}]})"),
               "test.json: key 'robots[0]': the robot at (0, 1.1) is not wholly inside the field");
  EXPECT_PRED2(contains, error_of(R"({"name": "x", "duration_s": 1,
                            "robots": [{"team": "yellow", "id": 1, "x": 0, "y": 0},
                                       {"team": "blue", "id": 1, "x": 0.1, "y": 0}]})"),
               "test.json: key 'robots[1]': overlaps robots[0]");
  EXPECT_PRED2(contains, error_of(R"({"name": "x", "duration_s": 1, "ball": {"x": 2}})"),
               "test.json: key 'ball': the ball at (2, 0) is not inside the field or a goal");
  // Any other string is a team config file, relative to the scenario's folder ("" here).
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1, "teams": {"blue": "busy"}})"),
            "test.json: key 'teams.blue': cannot open team config file 'busy' (expected \"none\", "
            "\"idle\", a team config file or a team config object)");
  EXPECT_EQ(error_of(R"({"name": "x", "duration_s": 1, "teams": {"yellow": {"file": "a.json"}}})"),
            "test.json: key 'teams.yellow.file': unknown key (expected one of: goalie, tactics, "
            "playbook, adaptation, parameters)");
}

TEST(ScenarioTest, BadEventsNameTheirKey) {
  const auto with_event = [](const std::string& event) {
    return error_of(R"({"name": "x", "duration_s": 2,
                        "robots": [{"team": "yellow", "id": 0, "x": 0, "y": 0}],
                        "events": [)" +
                    event + "]}");
  };
  EXPECT_PRED2(contains, with_event(R"({"t": 0, "referee": "x"})"),
               "test.json: key 'events[0].referee': expected one RefBox character");
  EXPECT_EQ(with_event(R"({"t": 3, "referee": "S"})"),
            "test.json: key 'events[0].t': must be in [0, duration_s = 2], got 3");
  EXPECT_EQ(
      with_event(R"({"t": 0, "robot": "blue/0", "command": {}})"),
      "test.json: key 'events[0].robot': blue/0 is not on the field (it is not listed in robots)");
  EXPECT_EQ(
      with_event(R"({"t": 0, "robot": "yellow-0", "command": {}})"),
      "test.json: key 'events[0].robot': expected \"yellow/ID\" or \"blue/ID\", got \"yellow-0\"");
  EXPECT_EQ(with_event(R"({"t": 0, "robot": "yellow/0", "command": {"vx": "fast"}})"),
            "test.json: key 'events[0].command.vx': expected a number, got string \"fast\"");
  EXPECT_PRED2(contains, with_event(R"({"t": 0, "robot": "yellow/0", "command": {"spin": 1}})"),
               "test.json: key 'events[0].command.spin': unknown key");
  EXPECT_EQ(
      with_event(R"({"t": 0, "referee": "S", "place_ball": {"x": 0}})"),
      "test.json: key 'events[0]': an event needs exactly one of command, referee, place_ball");
  EXPECT_EQ(with_event(R"({"t": 0, "robot": "yellow/0", "referee": "S"})"),
            "test.json: key 'events[0].robot': is only allowed with a command");
  EXPECT_PRED2(contains, with_event(R"({"t": 1, "place_ball": {"x": 0, "y": 5}})"),
               "test.json: key 'events[0].place_ball': the ball at (0, 5) is not inside");
}

TEST(ScenarioTest, MissingFileAndSyntaxErrorsAreResults) {
  const arena::testing::TempDir dir;
  const Result<Scenario> missing = load_scenario(dir.path() / "absent.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_PRED2(contains, std::string(missing.error().what()), "absent.json: cannot open file");
  const auto file = dir.write("bad.json", "{\n  \"name\": \"x\",\n  \"duration_s\": 1,,\n}\n");
  const Result<Scenario> bad = load_scenario(file);
  ASSERT_FALSE(bad.ok());
  EXPECT_PRED2(contains, std::string(bad.error().what()), file.string() + ":3:19: ");
}

TEST(ScenarioTest, FrameCountIsFloorOfDurationTimesFrameRatePlusOne) {
  for (const double duration : {1.0, 0.99, 2.5, 0.01}) {
    Scenario s = parse_ok(R"({"name": "x", "duration_s": 1})");
    s.duration_s = duration;
    MatchSummary summary;
    const auto frames = run_frames(s, 1, &summary);
    const auto expected = static_cast<std::size_t>(std::floor(duration * 30)) + 1;
    EXPECT_EQ(frames.size(), expected) << duration;
    EXPECT_EQ(summary.frames, static_cast<std::int64_t>(expected));
    EXPECT_EQ(frames.front().at("tick"), 0);
    EXPECT_EQ(frames.back().at("tick").get<std::int64_t>(), summary.ticks);
  }
  Scenario fast =
      parse_ok(R"({"name": "x", "duration_s": 1, "config": {"camera": {"frame_hz": 60}}})");
  EXPECT_EQ(run_frames(fast, 1).size(), 61u);
}

TEST(ScenarioTest, EventsApplyAtTheirTick) {
  // Ticks are 1/240 s and frames every 8 ticks: 0.5 s is tick 120 (a frame), 0.51 s is tick 122.
  const Scenario s = parse_ok(R"({"name": "x", "duration_s": 1,
      "events": [{"t": 0.5, "place_ball": {"x": 0.3, "y": 0.2}},
                 {"t": 0.51, "place_ball": {"x": -0.3, "y": -0.2}},
                 {"t": 0.25, "referee": "S"}]})");
  const auto frames = run_frames(s, 1);
  EXPECT_EQ(frame_at(frames, 112).at("ball").at("x"), 0.0);
  EXPECT_EQ(frame_at(frames, 120).at("ball").at("x"), 0.3);  // applied before the frame line
  EXPECT_EQ(frame_at(frames, 120).at("ball").at("y"), 0.2);
  EXPECT_EQ(frame_at(frames, 128).at("ball").at("x"), -0.3);
  // 'S' is issued at tick 60 and delivered 0.1 s (24 ticks) later, at tick 84.
  EXPECT_TRUE(frame_at(frames, 56).at("referee").is_null());
  EXPECT_EQ(frame_at(frames, 64).at("referee"), "S");
  EXPECT_EQ(frame_at(frames, 64).at("phase"), "stopped");
  EXPECT_FALSE(frame_at(frames, 80).contains("delivered"));
  EXPECT_EQ(frame_at(frames, 88).at("delivered"), Json::array({"S"}));
}

TEST(ScenarioTest, EventsOfOneTickApplyInFileOrder) {
  const Scenario s = parse_ok(R"({"name": "x", "duration_s": 0.5,
      "events": [{"t": 0.2, "place_ball": {"x": 0.5, "y": 0}},
                 {"t": 0.1, "place_ball": {"x": 0.1, "y": 0}},
                 {"t": 0.2, "place_ball": {"x": -0.5, "y": 0}}]})");
  const auto frames = run_frames(s, 1);
  EXPECT_EQ(frame_at(frames, 24).at("ball").at("x"), 0.1);
  EXPECT_EQ(frame_at(frames, 48).at("ball").at("x"), -0.5);
}

TEST(ScenarioTest, ScriptedCommandIsResentEveryControlPeriod) {
  // One command at t = 0; the watchdog (0.1 s) would stop the robot if it were sent once.
  const Scenario s = parse_ok(R"({"name": "x", "duration_s": 1,
      "config": {"radio": {"loss_rate": 0}},
      "robots": [{"team": "yellow", "id": 2, "x": -1, "y": 0, "theta": 0}],
      "events": [{"t": 0, "robot": "yellow/2", "command": {"vx": 1}}]})");
  MatchSummary summary;
  const auto frames = run_frames(s, 1, &summary);
  for (std::int64_t tick : {120, 160, 200, 240}) {
    EXPECT_NEAR(frame_at(frames, tick).at("robots")[0].at("vx").get<double>(), 1.0, 0.02) << tick;
  }
  // Sent at ticks 0, 8, ..., 240: 31 packets; the last is still in flight at the end.
  const auto& yellow = summary.radio[sim::wire::index(sim::wire::TeamColour::kYellow)];
  EXPECT_EQ(yellow.sent, 31);
  EXPECT_EQ(yellow.lost, 0);
  EXPECT_EQ(yellow.delivered, 30);
  EXPECT_EQ(summary.radio[sim::wire::index(sim::wire::TeamColour::kBlue)].sent, 0);
}

TEST(ScenarioTest, NextCommandReplacesThePreviousOne) {
  const Scenario s = parse_ok(R"({"name": "x", "duration_s": 1.5,
      "config": {"radio": {"loss_rate": 0}},
      "robots": [{"team": "blue", "id": 0, "x": 0, "y": 0, "theta": 0}],
      "events": [{"t": 0, "robot": "blue/0", "command": {"vx": 1}},
                 {"t": 0.5, "robot": "blue/0", "command": {"vx": 0}}]})");
  const auto frames = run_frames(s, 1);
  EXPECT_NEAR(frame_at(frames, 112).at("robots")[0].at("vx").get<double>(), 1.0, 0.02);
  EXPECT_NEAR(frame_at(frames, 360).at("robots")[0].at("vx").get<double>(), 0.0, 1e-3);
}

TEST(ScenarioTest, StartsRunningUnlessARefereeEventAtZero) {
  const auto frames = run_frames(parse_ok(R"({"name": "x", "duration_s": 0.1})"), 1);
  EXPECT_EQ(frames.front().at("phase"), "running");
  const auto halted = run_frames(
      parse_ok(R"({"name": "x", "duration_s": 0.1, "events": [{"t": 0, "referee": "H"}]})"), 1);
  EXPECT_EQ(halted.front().at("phase"), "halted");
  EXPECT_EQ(halted.front().at("referee"), "H");
}

TEST(ScenarioTest, RunToDirWritesLogAndSummary) {
  const arena::testing::TempDir dir;
  const Scenario s = parse_ok(R"({"name": "x", "duration_s": 0.5, "ball": {"vx": 1}})");
  const Result<MatchSummary> r = run_scenario_to_dir(s, 3, dir.path() / "out");
  ASSERT_TRUE(r.ok()) << r.error().what();
  const std::string log = arena::testing::read_file(dir.path() / "out" / "log.jsonl");
  const Json summary = Json::parse(arena::testing::read_file(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary.at("log_digest"), sha256_hex(log));
  EXPECT_EQ(summary.at("frames"), 16);
  EXPECT_EQ(summary.at("seed"), 3);
  EXPECT_TRUE(summary.contains("wall_time_s"));
  EXPECT_EQ(log.find("wall_time"), std::string::npos);
}

}  // namespace
}  // namespace arena

// A scenario team with a team config acts: it is given the scenario's force start, its
// packets go out through its own radio, its pinned tactic drives its robot, every frame line
// records each robot's tactic and packet, and a scripted command for one of its robots wins over
// the team for that robot.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

struct ActingRun {
  MatchSummary summary;
  std::vector<Json> frames;
};

ActingRun run(const std::string& events) {
  const Result<Scenario> s = parse_scenario(
      R"({"name": "acting", "duration_s": 2.0,
          "config": {"perception": "detections", "radio": {"loss_rate": 0}},
          "robots": [{"team": "yellow", "id": 1, "x": -0.5, "y": 0, "theta": 0}],
          "teams": {"yellow": {"goalie": null, "tactics": {"1": "position {500 0} 0"}}},
          "events": [)" +
          events + "]}",
      "acting.json");
  EXPECT_TRUE(s.ok()) << s.error().what();
  ActingRun r;
  if (!s.ok()) return r;
  StringLogSink sink;
  r.summary = run_scenario(s.value(), 1, sink);
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") == "frame") r.frames.push_back(std::move(j));
  }
  return r;
}

const Json& yellow_1(const Json& frame) {
  return frame.at("robots").at(0);
}

TEST(ActingTeamTest, APinnedTacticDrivesItsRobotAndEveryFrameRecordsIt) {
  const ActingRun r = run("");
  ASSERT_FALSE(r.frames.empty());
  // No referee event at t = 0: the game runs as after a force start, and the team is told so.
  EXPECT_EQ(r.frames.front().at("delivered"), Json::array({"s"}));
  EXPECT_GT(r.summary.radio[sim::wire::index(sim::wire::TeamColour::kYellow)].sent, 0)
      << "the team's packets go out through the yellow radio";
  // Yellow attacks +x in the first half: its frame is the world frame, so it drives to (0.5, 0).
  const Json& end = yellow_1(r.frames.back());
  EXPECT_NEAR(end.at("x").get<double>(), 0.5, 0.05);
  EXPECT_NEAR(end.at("y").get<double>(), 0.0, 0.05);
  const Json& middle = r.frames[r.frames.size() / 2].at("teams").at("yellow");
  ASSERT_TRUE(middle.contains("robots"));
  bool found = false;
  for (const Json& robot : middle.at("robots")) {
    if (robot.at("id") != 1) continue;
    found = true;
    EXPECT_EQ(robot.at("tactic"), "position {500 0} 0");
    EXPECT_TRUE(robot.contains("packet"));
  }
  EXPECT_TRUE(found) << middle.dump();
}

TEST(ActingTeamTest, AScriptedCommandWinsOverTheTeamForItsRobot) {
  // Sideways at 0.5 m/s from t = 0: the team would drive the robot along +x instead.
  const ActingRun r = run(R"({"t": 0, "robot": "yellow/1", "command": {"vy": 0.5}})");
  ASSERT_FALSE(r.frames.empty());
  const Json& at_1s = r.frames.at(30);
  EXPECT_NEAR(yellow_1(at_1s).at("x").get<double>(), -0.5, 0.03);
  EXPECT_GT(yellow_1(at_1s).at("y").get<double>(), 0.3);
}

}  // namespace
}  // namespace arena

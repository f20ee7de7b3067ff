// The scenarios in scenarios/ show what their descriptions promise: each is run and its log
// and summary are checked for the effect (a kick at 3.5-4 m/s, a ball kept on the dribbler,
// a goal and the kickoff sequence, a free kick for a stuck ball, a penalty, robots that move
// apart while two teams perceive them).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "arena/run/scenario.h"

namespace arena {
namespace {

struct ShippedRun {
  MatchSummary summary;
  std::vector<Json> frames;
  std::string delivered;  // every RefBox character delivered, in order
};

ShippedRun run_shipped(const std::string& name) {
  const auto path = std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / (name + ".json");
  const Result<Scenario> s = load_scenario(path);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  ShippedRun run;
  if (!s.ok()) return run;
  StringLogSink sink;
  run.summary = run_scenario(s.value(), s.value().seed, sink);
  std::istringstream lines(sink.text());
  for (std::string line; std::getline(lines, line);) {
    Json j = Json::parse(line);
    if (j.at("type") != "frame") continue;
    if (j.contains("delivered")) {
      for (const Json& c : j.at("delivered")) run.delivered += c.get<std::string>();
    }
    run.frames.push_back(std::move(j));
  }
  return run;
}

double speed(const Json& v) {
  return std::hypot(v.at("vx").get<double>(), v.at("vy").get<double>());
}

bool has_event(const MatchSummary& s, const std::string& kind, sim::wire::TeamColour team) {
  for (const sim::RefereeEvent& e : s.referee_events) {
    if (e.kind == kind && e.team == team) return true;
  }
  return false;
}

TEST(ShippedScenariosTest, BallRollsFreeAndStops) {
  const ShippedRun r = run_shipped("ball_roll");
  ASSERT_FALSE(r.frames.empty());
  EXPECT_GT(speed(r.frames.front().at("ball")), 1.0);
  EXPECT_EQ(speed(r.frames.back().at("ball")), 0.0);
  EXPECT_TRUE(r.summary.referee_events.empty());
}

TEST(ShippedScenariosTest, StraightKickLeavesAt3_5To4Mps) {
  const ShippedRun r = run_shipped("straight_kick");
  double fastest = 0;
  for (const Json& f : r.frames) fastest = std::max(fastest, speed(f.at("ball")));
  EXPECT_GE(fastest, 3.5);
  EXPECT_LE(fastest, 4.0 + 1e-6);
}

TEST(ShippedScenariosTest, DribbleAndTurnKeepsTheBallOnTheBar) {
  const ShippedRun r = run_shipped("dribble_and_turn");
  double turned = 0;
  for (const Json& f : r.frames) {
    const Json& robot = f.at("robots")[0];
    const Json& ball = f.at("ball");
    const double dx = ball.at("x").get<double>() - robot.at("x").get<double>();
    const double dy = ball.at("y").get<double>() - robot.at("y").get<double>();
    EXPECT_LT(std::hypot(dx, dy), 0.105) << "ball lost at t = " << f.at("t");
    turned = std::max(turned, std::abs(robot.at("theta").get<double>()));
  }
  EXPECT_GT(turned, 1.0);
}

TEST(ShippedScenariosTest, GoalScoresAndStartsTheKickoff) {
  const ShippedRun r = run_shipped("goal_and_kickoff");
  EXPECT_EQ(r.summary.score.yellow, 1);
  EXPECT_EQ(r.summary.score.blue, 0);
  EXPECT_EQ(r.delivered, "gSK ");  // goal, stop, kickoff for the team that conceded, ready
}

TEST(ShippedScenariosTest, StuckBallGivesAFreeKick) {
  const ShippedRun r = run_shipped("stuck_ball");
  EXPECT_TRUE(has_event(r.summary, "free_kick", sim::wire::TeamColour::kBlue));
  EXPECT_EQ(r.delivered, "SF");
}

// Physics does not depend on how the idle teams perceive (they send nothing), so the cheap
// detections mode shows the motion of the pixel scenario.
TEST(ShippedScenariosTest, PerceptionMovingPassesARobotCatchesTheBallAndKeepsRobotsApart) {
  const auto path =
      std::filesystem::path(STP_ARENA_SOURCE_DIR) / "scenarios" / "perception_moving.json";
  Result<Scenario> s = load_scenario(path);
  ASSERT_TRUE(s.ok()) << s.error().what();
  EXPECT_TRUE(s.value().teams.yellow.has_team() && s.value().teams.blue.has_team());
  s.value().perception.mode = PerceptionMode::kDetections;
  StringLogSink sink;
  run_scenario(s.value(), s.value().seed, sink);
  std::istringstream lines(sink.text());
  double closest_pass = 1e9, closest_robots = 1e9;
  Json last;
  for (std::string line; std::getline(lines, line);) {
    Json f = Json::parse(line);
    if (f.at("type") != "frame") continue;
    const Json& robots = f.at("robots");
    const Json& ball = f.at("ball");
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const double bx = ball.at("x").get<double>() - robots[i].at("x").get<double>();
      const double by = ball.at("y").get<double>() - robots[i].at("y").get<double>();
      if (robots[i].at("team") == "yellow" && robots[i].at("id") == 2)
        closest_pass = std::min(closest_pass, std::hypot(bx, by));
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const double dx = robots[i].at("x").get<double>() - robots[j].at("x").get<double>();
        const double dy = robots[i].at("y").get<double>() - robots[j].at("y").get<double>();
        closest_robots = std::min(closest_robots, std::hypot(dx, dy));
      }
    }
    last = std::move(f);
  }
  EXPECT_LT(closest_pass, 0.25) << "the ball rolls past yellow/2";
  EXPECT_GT(closest_robots, 0.2) << "no two robots touch, so every pattern stays readable";
  const Json& holder = last.at("robots")[6];  // blue/2
  ASSERT_EQ(holder.at("id"), 2);
  const double hx = last.at("ball").at("x").get<double>() - holder.at("x").get<double>();
  const double hy = last.at("ball").at("y").get<double>() - holder.at("y").get<double>();
  EXPECT_LT(std::hypot(hx, hy), 0.105) << "blue/2 holds the ball on its dribbler at the end";
  EXPECT_LT(speed(last.at("ball")), 0.01) << "at rest on the dribbler";
}

TEST(ShippedScenariosTest, DefenseAreaTouchGivesAPenalty) {
  const ShippedRun r = run_shipped("defense_area_touch");
  EXPECT_TRUE(has_event(r.summary, "penalty", sim::wire::TeamColour::kBlue));
  EXPECT_EQ(r.delivered, "SP ");
}

}  // namespace
}  // namespace arena

// The stop tactic (stp/tactics/stop.cpp, paper Table 2): stands still where it may, and first
// walks out of a forbidden place (the ball's circle in a stop, our defense area) to the
// nearest legal point, without creeping once it stands legal.
#include "stp/tactics/stop.h"

#include <gtest/gtest.h>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;

world::Belief belief_with_robot(Vec2 ball, Vec2 robot, world::RunState run) {
  world::Belief b;
  b.game.run = run;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  world::OwnRobot r;
  r.id = 3;
  r.pos_m = robot;
  r.theta_rad = 0.7;
  b.own.push_back(r);
  return b;
}

struct Ran {
  TacticOutput out;
  double estimate_s;
};

Ran run(const world::Belief& b) {
  Stop t;
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  const TacticContext ctx{b, 3, roles, rng};
  return {t.run(ctx), t.estimated_time_s(ctx)};
}

TEST(StopTacticTest, StandsStillWhereItMayStand) {
  const Ran r = run(belief_with_robot({0.0, 0.0}, {0.3, 0.2}, world::RunState::kRunning));
  EXPECT_EQ(r.out.request.machine, skills::Machine::kStop);
  EXPECT_EQ(r.estimate_s, 0.0);
  EXPECT_EQ(Stop().name(), "stop");
}

TEST(StopTacticTest, LeavesTheBallsCircleDuringAStop) {
  const Ran r = run(belief_with_robot({0.3, 0.0}, {0.0, 0.0}, world::RunState::kStopped));
  EXPECT_EQ(r.out.request.machine, skills::Machine::kPosition);
  // Straight away from the ball to 0.5 + 0.09 + 0.02 m: (0.3 - 0.61, 0).
  EXPECT_NEAR(r.out.request.params.target_m.x, -0.31, kTol);
  EXPECT_NEAR(r.out.request.params.target_m.y, 0.0, kTol);
  EXPECT_EQ(r.out.request.params.theta_rad, 0.7);  // keeps its heading
  EXPECT_EQ(r.out.request.params.ball_keep_out_m, 0.5);
  EXPECT_GT(r.estimate_s, 0.0);
}

TEST(StopTacticTest, LeavesOurDefenseArea) {
  const Ran r = run(belief_with_robot({0.0, 0.0}, {-1.3, 0.0}, world::RunState::kRunning));
  EXPECT_EQ(r.out.request.machine, skills::Machine::kPosition);
  EXPECT_NEAR(r.out.request.params.target_m.x, -1.0, kTol);
  EXPECT_NEAR(r.out.request.params.target_m.y, 0.0, kTol);
}

TEST(StopTacticTest, DoesNotCreepOnceOutsideTheRuleItself) {
  // 0.6 m from the ball: the robot's edge is 0.51 m away, legal, though short of the 0.61 m a
  // walking robot aims for.
  const Ran r = run(belief_with_robot({0.0, 0.0}, {0.6, 0.0}, world::RunState::kStopped));
  EXPECT_EQ(r.out.request.machine, skills::Machine::kStop);
  EXPECT_EQ(r.estimate_s, 0.0);
  // 0.58 m: the edge is at 0.49 m, too close.
  const Ran close = run(belief_with_robot({0.0, 0.0}, {0.58, 0.0}, world::RunState::kStopped));
  EXPECT_EQ(close.out.request.machine, skills::Machine::kPosition);
}

}  // namespace
}  // namespace stp::tactics

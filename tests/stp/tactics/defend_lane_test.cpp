// The defend_lane tactic (stp/tactics/defend_lane.cpp, paper Table 2 and section 4.3): on the
// lane at its point nearest the ball for a still ball, pulled toward the ball's crossing of the
// lane as the ball comes faster; a ball-relative lane (Table 5) moves with the ball.
#include "stp/tactics/defend_lane.h"

#include <gtest/gtest.h>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;

world::Belief belief(Vec2 ball, Vec2 vel = {}) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  b.ball.vel_mps = vel;
  b.ball.pos_cov_m2 = {1e-6, 0.0, 1e-6};
  b.ball.vel_cov_m2ps2 = {1e-4, 0.0, 1e-4};
  world::OwnRobot me;
  me.id = 1;
  me.pos_m = {0.0, -1.0};
  b.own.push_back(me);
  return b;
}

TacticOutput run(DefendLane& t, const world::Belief& b) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, 1, roles, rng});
}

DefendLane lane_y_minus_half() {
  return DefendLane({Coordinate::Origin::kAbsolute, {-0.5, -0.5}},
                    {Coordinate::Origin::kAbsolute, {0.5, -0.5}});
}

TEST(DefendLaneTacticTest, StillBallIsMetAtTheLanesNearestPoint) {
  DefendLane t = lane_y_minus_half();
  EXPECT_EQ(t.name(), "defend_lane");
  const TacticOutput out = run(t, belief({0.2, 0.3}));
  EXPECT_EQ(out.request.machine, skills::Machine::kBlock);
  EXPECT_NEAR(out.request.params.target_m.x, 0.2, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, -0.5, kTol);
  EXPECT_TRUE(out.request.params.face_ball);
}

TEST(DefendLaneTacticTest, FasterBallPullsTheTargetToItsCrossing) {
  DefendLane t = lane_y_minus_half();
  const Vec2 ball{0.2, 0.3}, crossing{-0.2, -0.5};
  const Vec2 dir = (crossing - ball) / (crossing - ball).norm();
  double last = 0.2;
  for (double speed : {1.5, 3.0, 6.0}) {
    const Vec2 target = run(t, belief(ball, dir * speed)).request.params.target_m;
    EXPECT_NEAR(target.y, -0.5, kTol);
    EXPECT_LT(target.x, last) << speed;
    EXPECT_GT(target.x, crossing.x - kTol) << speed;
    last = target.x;
  }
  EXPECT_NEAR(last, crossing.x, 0.01);
}

TEST(DefendLaneTacticTest, BallRelativeLaneMovesWithTheBall) {
  // Table 5: `defend_lane {B 0 -200} {B 1175 -200}`, a still ball at (0.3, 0.4): the lane runs
  // from (0.3, 0.2) to (1.475, 0.2) and its point nearest the ball is its first end.
  DefendLane t({Coordinate::Origin::kBall, {0.0, -0.2}},
               {Coordinate::Origin::kBall, {1.175, -0.2}});
  const Vec2 target = run(t, belief({0.3, 0.4})).request.params.target_m;
  EXPECT_NEAR(target.x, 0.3, kTol);
  EXPECT_NEAR(target.y, 0.2, kTol);
}

TEST(DefendLaneTacticTest, EstimatePrefersTheNearerRobot) {
  const DefendLane t = lane_y_minus_half();
  world::Belief b = belief({0.2, 0.3});
  world::OwnRobot near;
  near.id = 2;
  near.pos_m = {0.1, -0.4};
  b.own.push_back(near);
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  EXPECT_LT(t.estimated_time_s(TacticContext{b, 2, roles, rng}),
            t.estimated_time_s(TacticContext{b, 1, roles, rng}));
}

}  // namespace
}  // namespace stp::tactics

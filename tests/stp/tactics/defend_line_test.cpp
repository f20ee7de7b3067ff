// The defend_line tactic (stp/tactics/defend_line.cpp, paper Table 2 and section 4.3): the
// defense line at eval::defense_distance in front of the segment, the target between the shot
// lines where blocking either end takes equal time, pulled toward the ball's crossing as the
// ball comes faster; other robots shadow the segment but the robot itself does not; the
// placement rules hold; while the ball is out of play the point, once chosen, stays.
#include "stp/tactics/defend_line.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
constexpr int kMe = 1;

world::Belief belief(Vec2 ball, Vec2 ball_vel = {}) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.pos_m = ball;
  b.ball.vel_mps = ball_vel;
  b.ball.pos_cov_m2 = {1e-6, 0.0, 1e-6};
  b.ball.vel_cov_m2ps2 = {1e-4, 0.0, 1e-4};
  world::OwnRobot me;
  me.id = kMe;
  me.pos_m = {0.5, -0.8};
  b.own.push_back(me);
  return b;
}

void add_robot(world::Belief& b, int id, Vec2 p) {
  world::OwnRobot r;
  r.id = id;
  r.pos_m = p;
  b.own.push_back(r);
}

TacticOutput run(DefendLine& t, const world::Belief& b, int id = kMe) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, id, roles, rng});
}

double estimate(const DefendLine& t, const world::Belief& b, int id) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.estimated_time_s(TacticContext{b, id, roles, rng});
}

// Our goal mouth, guarded 0.4 m out (min = max): the defense line is x = -1.0.
DefendLine goal_line_at_04() {
  return DefendLine({Coordinate::Origin::kAbsolute, {-1.4, 0.35}},
                    {Coordinate::Origin::kAbsolute, {-1.4, -0.35}}, 0.4, 0.4);
}

TEST(DefendLineTacticTest, StillBallInFrontPutsTheDefenderOnTheCentreFacingTheBall) {
  DefendLine t = goal_line_at_04();
  EXPECT_EQ(t.name(), "defend_line");
  EXPECT_FALSE(t.active());
  const TacticOutput out = run(t, belief({0.0, 0.0}));
  EXPECT_EQ(out.request.machine, skills::Machine::kBlock);
  EXPECT_NEAR(out.request.params.target_m.x, -1.0, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_TRUE(out.request.params.face_ball);
  EXPECT_NEAR(out.request.params.theta_rad, 0.0, kTol);
  EXPECT_TRUE(out.request.params.avoid_our_defense_area);
  ASSERT_TRUE(out.debug.target_m);
  EXPECT_EQ(*out.debug.target_m, out.request.params.target_m);
}

TEST(DefendLineTacticTest, StillBallToTheSideEqualisesTheTimesToBlockEitherEnd) {
  DefendLine t = goal_line_at_04();
  const Vec2 ball{-0.4, 0.5};
  const Vec2 target = run(t, belief(ball)).request.params.target_m;
  // By hand: the ball is 1.0 m out, the line 0.4 m, so the shots to the posts cross the line
  // 0.6 of the way from the ball: p1 = (-1.0, 0.41), p2 = (-1.0, -0.01). The robot blocks the
  // shot to p_i from R / sin(theta_i) inside it and stands where its distances to those two
  // points are in the ratio of the ball's.
  const Vec2 p1{-1.0, 0.41}, p2{-1.0, -0.01};
  const auto inset = [&](Vec2 p) {
    const Vec2 s = ball - p;
    return 0.09 * s.norm() / s.x;  // 1 / sin of the shot's angle with the (vertical) line
  };
  const Vec2 q1{-1.0, p1.y - inset(p1)}, q2{-1.0, p2.y + inset(p2)};
  const double d1 = (ball - q1).norm(), d2 = (ball - q2).norm();
  const double y = q1.y - (q1.y - q2.y) * d1 / (d1 + d2);
  EXPECT_NEAR(target.x, -1.0, kTol);
  EXPECT_NEAR(target.y, y, kTol);
  EXPECT_LT(target.y, p1.y);
  EXPECT_GT(target.y, p2.y);
}

TEST(DefendLineTacticTest, FasterBallTowardTheLinePullsTheTargetToItsCrossing) {
  DefendLine t = goal_line_at_04();
  const Vec2 ball{-0.4, 0.3};
  // The shot lines cross x = -1.0 at y = 0.33 and y = -0.09; the ball rolls toward (-1.0, 0).
  const Vec2 crossing{-1.0, 0.0};
  const Vec2 dir = (crossing - ball) / (crossing - ball).norm();
  const double still = run(t, belief(ball)).request.params.target_m.y;
  EXPECT_GT(still, 0.05);
  double last = still;
  // (Slower than about 0.9 m/s the ball stops before the line: no interception at all.)
  for (double speed : {1.0, 2.0, 4.0, 6.0}) {
    const Vec2 target = run(t, belief(ball, dir * speed)).request.params.target_m;
    EXPECT_NEAR(target.x, -1.0, kTol) << speed;
    EXPECT_LT(target.y, last) << speed;
    EXPECT_GE(target.y, crossing.y - kTol) << speed;
    last = target.y;
  }
  EXPECT_NEAR(last, crossing.y, 0.01) << still;  // a 6 m/s kick: intercept
}

TEST(DefendLineTacticTest, DistanceShrinksTowardMinAsTheBallMovesToTheSide) {
  DefendLine t({Coordinate::Origin::kAbsolute, {-1.4, 0.35}},
               {Coordinate::Origin::kAbsolute, {-1.4, -0.35}}, 0.3, 0.6);
  // Straight in front: max.
  EXPECT_NEAR(run(t, belief({0.0, 0.0})).request.params.target_m.x, -0.8, kTol);
  // 45 degrees off the centre's normal: 0.3 + cos(45 deg) 0.3.
  EXPECT_NEAR(run(t, belief({-0.6, 0.8})).request.params.target_m.x,
              -1.4 + 0.3 + std::sqrt(0.5) * 0.3, kTol);
}

TEST(DefendLineTacticTest, OtherRobotsShadowTheSegmentButTheDefenderItselfDoesNot) {
  DefendLine t = goal_line_at_04();
  world::Belief b = belief({0.0, 0.0});
  b.own[0].pos_m = {-1.0, 0.0};  // the defender on its own target changes nothing
  EXPECT_NEAR(run(t, b).request.params.target_m.y, 0.0, kTol);
  // A teammate (the goalie) covering the upper part of the goal: guard the lower part.
  add_robot(b, 0, {-1.29, 0.15});
  const Vec2 target = run(t, b).request.params.target_m;
  EXPECT_LT(target.y, -0.02);
  EXPECT_NEAR(target.x, -1.0, kTol);
}

TEST(DefendLineTacticTest, NeverStandsInOurDefenseArea) {
  // Guarding the goal mouth 0.1 m out would be inside the area: out to its grown front edge.
  DefendLine t({Coordinate::Origin::kAbsolute, {-1.4, 0.35}},
               {Coordinate::Origin::kAbsolute, {-1.4, -0.35}}, 0.0, 0.1);
  for (double y : {-0.6, 0.0, 0.4}) {
    const Vec2 p = run(t, belief({-0.3, y})).request.params.target_m;
    EXPECT_TRUE(p.x >= -1.03 - kTol || std::abs(p.y) >= 0.62 - kTol) << y;
  }
}

TEST(DefendLineTacticTest, StoppageKeepsTheTargetOutOfTheBallsCircle) {
  DefendLine t = goal_line_at_04();
  world::Belief b = belief({-0.6, 0.0});
  b.game.run = world::RunState::kStopped;
  const TacticOutput out = run(t, b);
  // The line point (-1.0, 0) is 0.4 m from the ball; outward is the defense area, so the
  // target is a legal point of the 0.61 m circle.
  EXPECT_GE((out.request.params.target_m - b.ball.pos_m).norm(), 0.61 - kTol);
  EXPECT_TRUE(is_legal_position(b, out.request.params.target_m, Placement::kFieldPlayer));
  EXPECT_EQ(out.request.params.ball_keep_out_m, 0.5);
}

TEST(DefendLineTacticTest, WhileTheBallIsOutOfPlayThePointStaysAsTeammatesMove) {
  // A kickoff set up: the goalie shadows the upper part of the goal, so the defender guards
  // the lower part. The goalie then steps across to shadow the lower part: in play the
  // defender would cross over, but with the ball still on the spot it keeps its point.
  DefendLine t = goal_line_at_04();
  world::Belief b = belief({0.0, 0.0});
  b.game.run = world::RunState::kRestartSetup;
  b.game.restart = world::Restart::kKickoff;
  add_robot(b, 0, {-1.29, 0.15});
  const Vec2 first = run(t, b).request.params.target_m;
  EXPECT_LT(first.y, -0.02);
  b.own[1].pos_m = {-1.29, -0.15};
  EXPECT_NEAR((run(t, b).request.params.target_m - first).norm(), 0.0, kTol);
  // The ball moves (the kick): the point is chosen afresh, on the upper side now.
  b.game.run = world::RunState::kRunning;
  b.ball.pos_m = {0.1, 0.0};
  EXPECT_GT(run(t, b).request.params.target_m.y, 0.02);
}

TEST(DefendLineTacticTest, EstimatePrefersTheNearerRobot) {
  const DefendLine t = goal_line_at_04();
  world::Belief b = belief({0.0, 0.0});
  add_robot(b, 2, {-0.9, 0.1});
  EXPECT_LT(estimate(t, b, 2), estimate(t, b, kMe));
}

}  // namespace
}  // namespace stp::tactics

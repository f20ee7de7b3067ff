// The position tactic and the placement rules every non-active tactic keeps
// (stp/tactics/position.cpp; paper Table 2; SSL 2004 laws): the target and heading as given, a
// target in either defense area moved to the area's grown edge, the stop distance during a
// stop and their restarts (not ours), our half at kickoff, and estimates that rank robots.
#include "stp/tactics/position.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stp::tactics {
namespace {

constexpr double kTol = 1e-9;
// Grown defense area edges for 0.09 m robots and the default 0.03 m margin: front at
// -1.4 + 0.25 + 0.15 = -1.0, sides at +-(0.5 + 0.15) = +-0.65.
constexpr double kAreaFront = -1.0;
constexpr double kAreaSide = 0.65;
// Ball to robot centre while the 500 mm rule holds: 0.5 + radius 0.09 + margin 0.02.
constexpr double kKeepOut = 0.61;

world::Belief running_belief(Vec2 ball) {
  world::Belief b;
  b.game.run = world::RunState::kRunning;
  b.ball.valid = true;
  b.ball.seen = true;
  b.ball.pos_m = ball;
  return b;
}

void add_robot(world::Belief& b, int id, Vec2 p) {
  world::OwnRobot r;
  r.id = id;
  r.pos_m = p;
  r.seen = true;
  b.own.push_back(r);
}

TacticOutput run(Tactic& t, const world::Belief& b, int id) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.run(TacticContext{b, id, roles, rng});
}

double estimate(const Tactic& t, const world::Belief& b, int id) {
  RoleBindings roles;
  sim::wire::RandomStream rng(1, "test");
  return t.estimated_time_s(TacticContext{b, id, roles, rng});
}

bool in_grown_our_area(Vec2 p) {
  return p.x < kAreaFront - kTol && std::abs(p.y) < kAreaSide - kTol;
}

TEST(PositionTacticTest, GoesToItsCoordinateAndHoldsItsHeading) {
  world::Belief b = running_belief({0.0, 0.0});
  add_robot(b, 1, {-0.5, 0.5});
  Position t({Coordinate::Origin::kAbsolute, {0.5, -0.3}}, 1.0);
  EXPECT_EQ(t.name(), "position");
  EXPECT_FALSE(t.active());
  const TacticOutput out = run(t, b, 1);
  EXPECT_EQ(out.request.machine, skills::Machine::kPosition);
  EXPECT_EQ(out.request.params.target_m, (Vec2{0.5, -0.3}));
  EXPECT_EQ(out.request.params.theta_rad, 1.0);
  EXPECT_FALSE(out.request.params.face_ball);
  EXPECT_TRUE(out.request.params.avoid_our_defense_area);
  EXPECT_EQ(out.request.params.ball_keep_out_m, 0.0);
  EXPECT_EQ(out.status, TacticStatus::kInProgress);
  ASSERT_TRUE(out.debug.target_m);
  EXPECT_EQ(*out.debug.target_m, (Vec2{0.5, -0.3}));
}

TEST(PositionTacticTest, BallRelativeCoordinateMovesWithTheBall) {
  world::Belief b = running_belief({0.2, 0.1});
  add_robot(b, 1, {0.0, 0.0});
  Position t({Coordinate::Origin::kBall, {-0.3, 0.0}}, 0.0);
  const Vec2 target = run(t, b, 1).request.params.target_m;
  EXPECT_NEAR(target.x, -0.1, kTol);
  EXPECT_NEAR(target.y, 0.1, kTol);
}

TEST(PositionTacticTest, TargetInOurDefenseAreaGoesToItsNearestGrownEdge) {
  const world::Belief b = running_belief({0.0, 0.0});
  // 0.17 m from the front edge, 0.07 m from the side: out by the side.
  EXPECT_EQ(legal_position(b, {-1.2, 0.55}, Placement::kFieldPlayer), (Vec2{-1.2, kAreaSide}));
  // Centred: out by the front.
  const Vec2 front = legal_position(b, {-1.2, 0.1}, Placement::kFieldPlayer);
  EXPECT_NEAR(front.x, kAreaFront, kTol);
  EXPECT_NEAR(front.y, 0.1, kTol);
  EXPECT_FALSE(in_grown_our_area(front));
  EXPECT_TRUE(in_grown_our_area({-1.2, 0.1}));
  // The goalie may stand there.
  EXPECT_EQ(legal_position(b, {-1.2, 0.1}, Placement::kGoalie), (Vec2{-1.2, 0.1}));
}

TEST(PositionTacticTest, TheirDefenseAreaIsLeftTooAndWallsAreKept) {
  const world::Belief b = running_belief({0.0, 0.0});
  const Vec2 p = legal_position(b, {1.3, 0.0}, Placement::kFieldPlayer);
  EXPECT_NEAR(p.x, 1.0, kTol);
  EXPECT_NEAR(p.y, 0.0, kTol);
  // Walls: 1.15 - 0.09 - 0.02 from the centre line.
  const Vec2 w = legal_position(b, {0.0, 2.0}, Placement::kFieldPlayer);
  EXPECT_NEAR(w.y, 1.04, kTol);
}

TEST(PositionTacticTest, StopKeepsTheWholeRobotHalfAMetreFromTheBall) {
  world::Belief b = running_belief({0.0, 0.0});
  b.game.run = world::RunState::kStopped;
  add_robot(b, 1, {1.0, 1.0});
  Position t({Coordinate::Origin::kAbsolute, {0.2, 0.0}}, 0.0);
  const TacticOutput out = run(t, b, 1);
  EXPECT_NEAR(out.request.params.target_m.x, kKeepOut, kTol);
  EXPECT_NEAR(out.request.params.target_m.y, 0.0, kTol);
  EXPECT_EQ(out.request.params.ball_keep_out_m, 0.5);
}

TEST(PositionTacticTest, TheirRestartKeepsOutButOursDoesNot) {
  world::Belief b = running_belief({0.0, 0.0});
  b.game.run = world::RunState::kRestartSetup;
  b.game.restart = world::Restart::kDirectFreeKick;
  b.game.restart_ours = false;
  EXPECT_TRUE(ball_keep_out_applies(b, Placement::kFieldPlayer));
  const Vec2 theirs = legal_position(b, {0.0, -0.3}, Placement::kFieldPlayer);
  EXPECT_NEAR(theirs.x, 0.0, kTol);
  EXPECT_NEAR(theirs.y, -kKeepOut, kTol);
  b.game.restart_ours = true;
  EXPECT_FALSE(ball_keep_out_applies(b, Placement::kFieldPlayer));
  EXPECT_EQ(legal_position(b, {0.0, -0.3}, Placement::kFieldPlayer), (Vec2{0.0, -0.3}));
}

TEST(PositionTacticTest, KeepOutNextToOurDefenseAreaFindsALegalPointOfTheCircle) {
  world::Belief b = running_belief({-0.97, 0.0});
  b.game.run = world::RunState::kStopped;
  // Straight out from the ball toward our goal is inside the defense area; of the legal points
  // of the 0.61 m circle (x >= -1.0 there), the nearest to the front edge's (-1.0, 0) are the
  // two at +-90 degrees, (-0.97, +-0.61).
  const Vec2 p = legal_position(b, {-1.1, 0.0}, Placement::kFieldPlayer);
  EXPECT_NEAR(p.x, -0.97, kTol);
  EXPECT_NEAR(std::abs(p.y), kKeepOut, kTol);
  EXPECT_TRUE(is_legal_position(b, p, Placement::kFieldPlayer));
}

TEST(PositionTacticTest, KickoffKeepsUsInOurHalf) {
  world::Belief b = running_belief({0.0, 0.0});
  b.game.run = world::RunState::kRestartSetup;
  b.game.restart = world::Restart::kKickoff;
  b.game.restart_ours = true;
  // Our kickoff: our half only (x <= -radius), no keep-out for us.
  EXPECT_EQ(legal_position(b, {0.3, 0.5}, Placement::kFieldPlayer), (Vec2{-0.09, 0.5}));
  // Theirs: also 0.61 m from the ball.
  b.game.restart_ours = false;
  const Vec2 p = legal_position(b, {0.3, 0.5}, Placement::kFieldPlayer);
  EXPECT_LE(p.x, -0.09);
  EXPECT_NEAR((p - b.ball.pos_m).norm(), kKeepOut, 1e-9);
}

TEST(PositionTacticTest, PenaltyKeepsTheOthersBehindTheBall) {
  world::Belief b = running_belief({0.95, 0.0});  // their penalty mark
  b.game.run = world::RunState::kRestartSetup;
  b.game.restart = world::Restart::kPenalty;
  b.game.restart_ours = true;
  EXPECT_NEAR(legal_position(b, {0.8, 0.6}, Placement::kFieldPlayer).x, 0.5, kTol);
  b.ball.pos_m = {-0.95, 0.0};  // ours, their penalty: 0.4 m on their side of the ball
  b.game.restart_ours = false;
  const Vec2 p = legal_position(b, {-1.0, 0.8}, Placement::kFieldPlayer);
  EXPECT_NEAR(p.x, -0.5, kTol);
  EXPECT_NEAR(p.y, 0.8, kTol);
}

TEST(PositionTacticTest, EstimatePrefersTheNearerRobot) {
  world::Belief b = running_belief({0.0, 0.0});
  add_robot(b, 1, {-0.4, 0.0});
  add_robot(b, 2, {1.0, 0.0});
  const Position t({Coordinate::Origin::kAbsolute, {-0.5, 0.0}}, 0.0);
  const double near = estimate(t, b, 1), far = estimate(t, b, 2);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, far);
  EXPECT_EQ(estimate(t, b, 9), kUnreachable_s);
}

}  // namespace
}  // namespace stp::tactics

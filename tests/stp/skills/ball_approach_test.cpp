// The approach geometry (stp/skills/ball_approach.cpp): a blocked approach is turned to the
// nearest open one, toward the robot's side, and an open one is kept.
#include "stp/skills/ball_approach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skill_test_world.h"
#include "stp/skills/skill_geometry.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kStage = kTouch + 0.1;  // touching position plus approach_gap_m

BallApproach approach_of(const world::Belief& b, const SkillRequest& r) {
  SkillMachine m;
  m.execute(r, b, kId);
  const SkillConfig cfg;
  const SkillContext ctx{b, b.own.front(), r.machine, r.params, *m.sensors(), m.entry(), 0.0, cfg};
  return ball_approach(ctx);
}

double angle_between(Vec2 a, Vec2 b) {
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
}

TEST(BallApproachTest, AnOpenApproachIsTheTargetLine) {
  const auto b = belief_with({-0.5, 0.3}, 0.0, Vec2{0.0, 0.0});
  const BallApproach a = approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(a.dir.x, 1.0, 1e-9);
  EXPECT_NEAR(a.behind_m.x, -kStage, 1e-9);
}

TEST(BallApproachTest, AnOpponentOnTheStagingPointTurnsTheApproachTowardTheRobot) {
  auto b = belief_with({-0.5, 0.3}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(7, {-kStage, 0.0}));
  const BallApproach a = approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan));
  // Clear of the opponent's body, on the robot's side (+y), turned no more than needed.
  EXPECT_GE((a.behind_m - b.opponents[0].pos_m).norm(), 2 * 0.09 + 0.02 - 1e-9);
  EXPECT_GE((a.touch_m - b.opponents[0].pos_m).norm(), 2 * 0.09 + 0.02 - 1e-9);
  EXPECT_GT(a.behind_m.y, 0.0);
  EXPECT_NEAR(a.behind_m.norm(), kStage, 1e-9);
  const double turned = angle_between(a.dir, {1.0, 0.0});
  EXPECT_GT(turned, 0.1);
  EXPECT_LE(turned, 1.5708 + 1e-9);
  // The robot on the other side: the approach turns the other way.
  b.own.front().pos_m = {-0.5, -0.3};
  EXPECT_LT(approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan)).behind_m.y, 0.0);
}

TEST(BallApproachTest, ATeammateOnTheStagingPointTurnsItToo) {
  auto b = belief_with({-0.5, 0.3}, 0.0, Vec2{0.0, 0.0});
  world::OwnRobot mate;
  mate.id = 3;
  mate.pos_m = {-kStage - 0.05, 0.02};
  b.own.push_back(mate);
  const BallApproach a = approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan));
  EXPECT_GE((a.behind_m - mate.pos_m).norm(), 0.2 - 1e-9);
}

// A ball 12 cm beside our defense area at the end wall: facing the wall, a field robot's
// staging and touching points lie in the area's keep-out (radius plus 5 cm), which the
// navigator never lets it enter; the approach turns out of it, still facing into the wall.
TEST(BallApproachTest, AFieldRobotComesAtABallBesideOurAreaFromOutsideTheKeepOut) {
  const Vec2 ball{-1.4 + kBallR, 0.5 + 0.12};
  const auto b = belief_with({-0.9, 0.9}, 0.0, ball);
  const BallApproach a = approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan));
  ASSERT_TRUE(a.against_wall);
  EXPECT_LT(a.dir.x, 0.0);
  EXPECT_FALSE(in_defense_area(b.field, a.behind_m, -1, 0.09 + 0.05));
  EXPECT_FALSE(in_defense_area(b.field, a.touch_m, -1, 0.09 + 0.05));
  // The goalie may stand in its area: its approach stays square to the wall.
  SkillRequest g = move_ball({1.4, 0.0}, KickMode::kKickAnywhere, TacticKind::kGoalie);
  g.machine = Machine::kGoalie;
  const BallApproach ga = approach_of(b, g);
  EXPECT_NEAR(ga.dir.x, -1.0, 1e-9);
}

// Every turn blocked (a ball in the corner, where only the bisector reaches it): the
// approach is the one it was, not a random one.
TEST(BallApproachTest, WithNoOpenApproachTheOriginalIsKept) {
  const Vec2 ball{1.4 - kBallR, 1.15 - kBallR};
  auto b = belief_with({1.0, 0.8}, 0.0, ball);
  b.opponents.push_back(opponent_at(7, ball - Vec2{0.2, 0.2}));
  const BallApproach a = approach_of(b, move_ball({0.0, 0.0}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(a.dir.x, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(a.dir.y, std::sqrt(0.5), 1e-9);
}

}  // namespace
}  // namespace stp::skills

// The approach geometry (stp/skills/ball_approach.cpp): a blocked approach to a ball at a wall
// or by a defense area is turned to the nearest open one, toward the robot's side; an open one,
// and any in the open field, is kept.
#include "stp/skills/ball_approach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skill_test_world.h"
#include "stp/skills/skill_geometry.h"
#include "stp/skills/skill_machine.h"
#include "stp/world/defense_area.h"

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

// A ball at the side wall, approached facing the wall: an opponent standing beside the
// staging point turns the approach away from it, on the robot's side, clear of its body and
// still facing into the wall (the front meets a ball at a wall only within about 50 degrees
// of square: further round, the robot's body would be in the wall).
TEST(BallApproachTest, ARobotOnTheStagingPointAtTheWallTurnsTheApproach) {
  const Vec2 ball{0.0, 1.15 - kBallR};
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  for (const double side : {-1.0, 1.0}) {
    auto b = belief_with({0.3 * side, 0.7}, 0.0, ball);
    b.opponents.push_back(opponent_at(7, ball + Vec2{-0.12 * side, -0.19}));
    const BallApproach a = approach_of(b, r);
    ASSERT_TRUE(a.against_wall);
    EXPECT_GE((a.behind_m - b.opponents[0].pos_m).norm(), 2 * 0.09 + 0.02 - 1e-9);
    EXPECT_GE((a.touch_m - b.opponents[0].pos_m).norm(), 2 * 0.09 + 0.02 - 1e-9);
    EXPECT_GT(a.behind_m.x * side, 0.0);
    EXPECT_GT(a.dir.y, 0.6);  // still facing into the wall
    EXPECT_GT(angle_between(a.dir, {0.0, 1.0}), 0.1);
  }
  // A teammate there turns it too.
  auto t = belief_with({-0.3, 0.7}, 0.0, ball);
  world::OwnRobot mate;
  mate.id = 3;
  mate.pos_m = ball + Vec2{0.1, -0.23};
  t.own.push_back(mate);
  const BallApproach a = approach_of(t, r);
  EXPECT_GE((a.behind_m - mate.pos_m).norm(), 0.2 - 1e-9);
  EXPECT_GE((a.touch_m - mate.pos_m).norm(), 0.2 - 1e-9);
}

// In the open a robot in the way moves on, or the ball does: the approach keeps the target
// line, so that a pass or a shot leaves along its aim.
TEST(BallApproachTest, InTheOpenAnOpponentBehindTheBallDoesNotTurnTheApproach) {
  auto b = belief_with({-0.5, 0.3}, 0.0, Vec2{0.0, 0.0});
  b.opponents.push_back(opponent_at(7, {-kStage, 0.0}));
  const BallApproach a = approach_of(b, move_ball({1.4, 0.0}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(a.dir.x, 1.0, 1e-9);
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
  EXPECT_FALSE(stp::world::in_defense_area(b.field, a.behind_m, -1, 0.09 + 0.05));
  EXPECT_FALSE(stp::world::in_defense_area(b.field, a.touch_m, -1, 0.09 + 0.05));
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

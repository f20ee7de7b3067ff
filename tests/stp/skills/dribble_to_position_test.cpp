// DribbleToPosition (stp/skills/dribble_to_position.cpp): carrying the ball to a pose, turning
// with it slowly (pivoting about the ball when the heading is far off), and the final heading.
#include "stp/skills/dribble_to_position.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

SkillRequest dribble_to(Vec2 target, double theta) {
  SkillRequest r;
  r.machine = Machine::kDribbleToPoint;
  r.params.tactic = TacticKind::kDribble;
  r.params.target_m = target;
  r.params.theta_rad = theta;
  return r;
}

TEST(DribbleToPositionTest, PivotsAboutTheBallTowardAFarOffHeading) {
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(dribble_to({0.5, 0.5}, 0.0), b, kId);
  ASSERT_EQ(m.skill(), Skill::kDribbleToPosition);
  // The way to the target is 0.90 rad off: turn by 2.5 rad/s x 1/30 s about the ball.
  const double h = 2.5 / 30;
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.theta_rad, h, kTol);
  EXPECT_NEAR(c.target_m.x, ball.x - kTouch * std::cos(h), kTol);
  EXPECT_NEAR(c.target_m.y, ball.y - kTouch * std::sin(h), kTol);
  EXPECT_TRUE(c.dribble);
  EXPECT_NEAR(c.max_speed_mps, 1.0, kTol);
}

TEST(DribbleToPositionTest, CarriesTheBallToTheTarget) {
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  // 0.3 m straight ahead: within one carrot, the ball goes exactly there (kMove).
  const nav::RobotCommand c = m.execute(dribble_to(ball + Vec2{0.3, 0.0}, 0.0), b, kId);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, ball.x + 0.3 - kTouch, kTol);
  EXPECT_NEAR(c.target_m.y, 0.0, kTol);
}

TEST(DribbleToPositionTest, TurnsToTheFinalHeadingOnArrival) {
  const Vec2 at{0, 0};
  const Vec2 ball = ball_at_front(at, 0.0, 0.005);
  auto b = belief_with(at, 0.0, ball);
  SkillMachine m;
  // The ball at its target (within 0.1 m): turn toward theta = 1 rad, pivoting.
  const nav::RobotCommand c = m.execute(dribble_to(ball + Vec2{0.05, 0.0}, 1.0), b, kId);
  EXPECT_NEAR(c.theta_rad, 2.5 / 30, kTol);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
}

TEST(DribbleToPositionTest, LosingTheBallGoesBackToGotoBall) {
  const Vec2 at{0, 0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.005));
  SkillMachine m;
  const SkillRequest r = dribble_to({1.0, 0.0}, 0.0);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kDribbleToPosition);
  next_frame(b);
  b.ball.pos_m = ball_at_front(at, 0.0, 0.1);  // 100 mm ahead: gone
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kDribbleToPosition, Cause::kBallTooFarToSide, Skill::kGotoBall),
            1);
}

}  // namespace
}  // namespace stp::skills

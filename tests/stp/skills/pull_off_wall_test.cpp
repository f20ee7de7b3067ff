// PullOffWall (stp/skills/pull_off_wall.cpp): a ball taken facing the wall is dribbled straight
// back off it until the robot could get behind it on the target line; then GotoBall takes over
// (and, the ball being on the front, DriveToGoal at once).
#include "stp/skills/pull_off_wall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skill_test_world.h"
#include "stp/skills/skill_machine.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;
constexpr double kUp = std::numbers::pi / 2;

TEST(PullOffWallTest, ABallOnTheWallIsDribbledStraightBack) {
  // The ball touches the +y wall (centre 21.5 mm off it) and the robot's front, facing +y.
  const Vec2 ball{0.0, 1.15 - kBallR};
  const Vec2 robot = ball - Vec2{0.0, kTouch + 0.005};
  auto b = belief_with(robot, kUp, ball);
  SkillMachine m;
  const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
  ASSERT_EQ(m.skill(), Skill::kPullOffWall);
  EXPECT_EQ(m.stats().count(Skill::kGotoBall, Cause::kBallOnWall, Skill::kPullOffWall), 1);
  EXPECT_EQ(c.mode, nav::CommandMode::kMove);
  EXPECT_NEAR(c.target_m.x, robot.x, kTol);
  EXPECT_NEAR(c.target_m.y, robot.y - 0.15, kTol);
  EXPECT_NEAR(c.theta_rad, kUp, kTol);  // the heading is held
  EXPECT_TRUE(c.dribble);
  EXPECT_NEAR(c.max_speed_mps, 0.5, kTol);
  EXPECT_EQ(c.kick_speed_mps, 0.0);
}

TEST(PullOffWallTest, OffTheWallItHandsTheBallOnToDriveToGoal) {
  const Vec2 ball{0.0, 1.15 - kBallR};
  auto b = belief_with(ball - Vec2{0.0, kTouch + 0.005}, kUp, ball);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kPullOffWall);
  // 0.2 m off: the staging point on the line to the target is still within 0.14 m of the wall.
  next_frame(b, 10);
  b.ball.pos_m = {0.0, 0.95};
  robot_of(b).pos_m = b.ball.pos_m - Vec2{0.0, kTouch + 0.005};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kPullOffWall);
  // 0.35 m off: the staging point is 0.25 m from the wall.
  next_frame(b, 10);
  b.ball.pos_m = {0.0, 0.8};
  robot_of(b).pos_m = b.ball.pos_m - Vec2{0.0, kTouch + 0.005};
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kDriveToGoal);
  ASSERT_EQ(m.frame_transitions().size(), 2u);
  EXPECT_EQ(m.frame_transitions()[0].cause, Cause::kBallOffWall);
  EXPECT_EQ(m.frame_transitions()[1].cause, Cause::kWithinDriveRange);
}

TEST(PullOffWallTest, LosingTheBallEndsIt) {
  const Vec2 ball{0.0, 1.15 - kBallR};
  auto b = belief_with(ball - Vec2{0.0, kTouch + 0.005}, kUp, ball);
  SkillMachine m;
  const SkillRequest r = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);
  m.execute(r, b, kId);
  ASSERT_EQ(m.skill(), Skill::kPullOffWall);
  next_frame(b);
  robot_of(b).pos_m.y -= 0.1;  // backed off without it
  m.execute(r, b, kId);
  EXPECT_EQ(m.skill(), Skill::kGotoBall);
  EXPECT_EQ(m.stats().count(Skill::kPullOffWall, Cause::kBallNotOnFront, Skill::kGotoBall), 1);
}

// On our end wall between the corner and our defense area the corner's bisector points at the
// area's side: the pull turns straight out into the field instead, so the ball is not carried
// over the area's line (a penalty). The same spot on their end wall keeps the bisector.
TEST(PullOffWallTest, BesideOurDefenseAreaThePullTurnsAwayFromIt) {
  const double hl = 1.4;
  for (const double side : {-1.0, 1.0}) {
    const Vec2 ball{side * (hl - kBallR), -0.75};
    const double facing = side < 0 ? std::numbers::pi : 0.0;
    const Vec2 robot = ball - Vec2{side * (kTouch + 0.005), 0.0};
    auto b = belief_with(robot, facing, ball);
    SkillMachine m;
    m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
    next_frame(b);
    robot_of(b).pos_m = ball - Vec2{side * (kTouch - 0.005), 0.0};  // on the dribbler
    const nav::RobotCommand c = m.execute(move_ball({1.4, 0.0}, KickMode::kKickIfWeCan), b, kId);
    ASSERT_EQ(m.skill(), Skill::kPullOffWall) << "side " << side;
    const Vec2 step = c.target_m - robot_of(b).pos_m;
    if (side < 0) {
      EXPECT_NEAR(step.x, 0.15, kTol);  // straight out of our end, not toward the area (+y)
      EXPECT_NEAR(step.y, 0.0, kTol);
    } else {
      EXPECT_NEAR(step.x, -0.15 / std::sqrt(2.0), kTol);  // the corner's bisector
      EXPECT_NEAR(step.y, 0.15 / std::sqrt(2.0), kTol);
    }
  }
}

}  // namespace
}  // namespace stp::skills

// The per-frame skill sensors (stp/skills/ball_sensors.cpp, paper section 4.2 and Table 4):
// ball_on_front with hysteresis, the held ball, can_kick, shot_is_good with the robot's own
// velocity, an opponent on the ball, stuck, distance from the walls.
#include "stp/skills/ball_sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skill_test_world.h"

namespace stp::skills {
namespace {

using namespace stp::skills::test;

constexpr double kTol = 1e-9;

BallSensors sense(const world::Belief& b, const SkillRequest& r, const BallSensors* prev = nullptr,
                  std::optional<sim::wire::Time> last_kick = std::nullopt) {
  return compute_ball_sensors(b, b.own.front(), r.machine, r.params, SkillConfig{}, prev,
                              last_kick);
}

const SkillRequest kShoot = move_ball({1.4, 0.0}, KickMode::kKickIfWeCan);

TEST(BallSensorsTest, OnFrontWithinTheGapAndTheFrontsWidth) {
  const Vec2 at{0.2, -0.3};
  // Gap 10 mm, 40 mm to the side (the front is 49.7 mm + 5 mm margin wide each side).
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.01, 0.04));
  BallSensors s = sense(b, kShoot);
  EXPECT_TRUE(s.ball_on_front);
  EXPECT_TRUE(s.ball_on_dribbler);  // 10 mm <= 12 mm reach + 8 mm noise
  EXPECT_NEAR(s.ball_front_gap_m, 0.01, kTol);
  EXPECT_NEAR(s.ball_local_m.y, 0.04, kTol);
  EXPECT_TRUE(s.ball_is_visible);

  b.ball.pos_m = ball_at_front(at, 0.0, 0.01, 0.06);  // off the side of the front
  EXPECT_FALSE(sense(b, kShoot).ball_on_front);
  b.ball.pos_m = ball_at_front(at, 0.0, 0.03);  // 30 mm: beyond the 20 mm to get on
  s = sense(b, kShoot);
  EXPECT_FALSE(s.ball_on_front);
  EXPECT_FALSE(s.ball_on_dribbler);
  b.ball.pos_m = at + Vec2{0.07, 0.0};  // the centre behind the front plane: beside the robot
  EXPECT_FALSE(sense(b, kShoot).ball_on_front);
}

TEST(BallSensorsTest, OnFrontHasHysteresis) {
  const Vec2 at{0.0, 0.0};
  auto b = belief_with(at, 0.0, ball_at_front(at, 0.0, 0.01));
  const BallSensors on = sense(b, kShoot);
  ASSERT_TRUE(on.ball_on_front);
  b.ball.pos_m = ball_at_front(at, 0.0, 0.03);
  EXPECT_TRUE(sense(b, kShoot, &on).ball_on_front);  // stays on up to 40 mm
  EXPECT_FALSE(sense(b, kShoot).ball_on_front);      // but does not get on at 30 mm
  b.ball.pos_m = ball_at_front(at, 0.0, 0.05);
  EXPECT_FALSE(sense(b, kShoot, &on).ball_on_front);
}

TEST(BallSensorsTest, FollowsTheRobotsHeading) {
  const Vec2 at{1.0, 0.5};
  const double up = std::numbers::pi / 2;
  auto b = belief_with(at, up, Vec2{1.0, 0.5 + kTouch + 0.005});
  const BallSensors s = sense(b, kShoot);
  EXPECT_TRUE(s.ball_on_front);
  EXPECT_NEAR(s.ball_local_m.x, kTouch + 0.005, kTol);
  EXPECT_NEAR(s.ball_local_m.y, 0.0, kTol);
}

TEST(BallSensorsTest, AHeldBallIsOnTheFrontAndHidden) {
  auto b = belief_with({0, 0}, 0.0, Vec2{0.5, 0.5});  // tracking's last position, stale
  b.ball.seen = false;
  b.ball.age_s = 0.4;
  b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, kId};
  BallSensors s = sense(b, kShoot);
  EXPECT_TRUE(s.ball_held);
  EXPECT_TRUE(s.ball_on_front);
  EXPECT_TRUE(s.ball_on_dribbler);
  EXPECT_FALSE(s.ball_is_visible);
  EXPECT_FALSE(s.ball_lost);
  // Held by someone else: neither ours nor visible; lost once unseen long enough.
  b.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOpponent, 7};
  b.ball.age_s = 0.6;
  s = sense(b, kShoot);
  EXPECT_FALSE(s.ball_on_front);
  EXPECT_FALSE(s.ball_is_visible);
  EXPECT_TRUE(s.ball_lost);
}

TEST(BallSensorsTest, CanKickNeedsAReadyKickerAndAGameThatAllowsIt) {
  auto b = belief_with({0, 0}, 0.0, ball_at_front({0, 0}, 0.0, 0.005));
  EXPECT_TRUE(sense(b, kShoot).can_kick);
  b.game.run = world::RunState::kHalted;
  EXPECT_FALSE(sense(b, kShoot).can_kick);
  b.game.run = world::RunState::kRestartReady;
  b.game.restart_ours = true;
  EXPECT_TRUE(sense(b, kShoot).can_kick);
  b.game.restart_ours = false;
  EXPECT_FALSE(sense(b, kShoot).can_kick);
  b.game.run = world::RunState::kRunning;
  // Kicked 0.4 s ago (96 ticks): the 0.5 s recharge is not over; at 0.5 s it is.
  b.time = sim::wire::Time{96};
  EXPECT_FALSE(sense(b, kShoot, nullptr, sim::wire::Time{0}).kicker_ready);
  EXPECT_FALSE(sense(b, kShoot, nullptr, sim::wire::Time{0}).can_kick);
  b.time = sim::wire::Time{120};
  EXPECT_TRUE(sense(b, kShoot, nullptr, sim::wire::Time{0}).can_kick);
}

TEST(BallSensorsTest, ShotIsGoodInsideTheTolerance) {
  const Vec2 ball = ball_at_front({0, 0}, 0.0, 0.005);
  auto b = belief_with({0, 0}, 0.0, ball);
  // 40 mm off at 1 m: atan(0.04) = 0.0400 rad inside 0.05; 60 mm: 0.0599 outside.
  BallSensors s = sense(b, move_ball(ball + Vec2{1.0, 0.04}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(s.aim_error_rad, std::atan(0.04), kTol);
  EXPECT_TRUE(s.shot_is_good);
  s = sense(b, move_ball(ball + Vec2{1.0, 0.06}, KickMode::kKickIfWeCan));
  EXPECT_FALSE(s.shot_is_good);
  // No kick asked: never a good shot, whatever the aim.
  EXPECT_FALSE(sense(b, move_ball(ball + Vec2{1.0, 0.0}, KickMode::kNoKick)).shot_is_good);
  // A clear takes anything within 0.6 rad: 0.3 rad off is fine.
  EXPECT_TRUE(
      sense(b, move_ball(ball + Vec2{std::cos(0.3), std::sin(0.3)}, KickMode::kKickAnywhere))
          .shot_is_good);
}

TEST(BallSensorsTest, TheKickCarriesTheRobotsVelocity) {
  const Vec2 ball = ball_at_front({0, 0}, 0.0, 0.005);
  auto b = belief_with({0, 0}, 0.0, ball);
  robot_of(b).vel_mps = {0.0, 0.5};  // sliding left while kicking at 4 m/s
  // The ball leaves along (4, 0.5): 0.1244 rad left of the heading.
  BallSensors s = sense(b, move_ball(ball + Vec2{1.0, 0.0}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(s.aim_error_rad, -std::atan2(0.5, 4.0), kTol);
  EXPECT_FALSE(s.shot_is_good);
  s = sense(b, move_ball(ball + Vec2{1.0, 0.125}, KickMode::kKickIfWeCan));
  EXPECT_NEAR(s.aim_error_rad, 0.0, kTol);
  EXPECT_TRUE(s.shot_is_good);
}

TEST(BallSensorsTest, OpponentOnTheBallWithHysteresis) {
  auto b = belief_with({-0.5, 0}, 0.0, Vec2{0, 0});
  b.opponents.push_back(opponent_at(4, {0.0, 0.09 + 0.0215 + 0.03}));  // 30 mm gap
  const BallSensors on = sense(b, kShoot);
  ASSERT_TRUE(on.opponent_on_ball);
  EXPECT_EQ(*on.opponent_on_ball, 4);
  EXPECT_NEAR(on.opponent_ball_gap_m, 0.03, kTol);
  b.opponents[0].pos_m = {0.0, 0.09 + 0.0215 + 0.06};  // 60 mm: not on, unless it was
  EXPECT_FALSE(sense(b, kShoot).opponent_on_ball);
  EXPECT_TRUE(sense(b, kShoot, &on).opponent_on_ball);
  b.opponents[0].pos_m = {0.0, 0.09 + 0.0215 + 0.09};
  EXPECT_FALSE(sense(b, kShoot, &on).opponent_on_ball);
}

TEST(BallSensorsTest, StuckAfterHalfASecondStill) {
  auto b = belief_with({0, 0}, 0.0, Vec2{1, 0});
  BallSensors s = sense(b, kShoot);
  EXPECT_FALSE(s.robot_stuck);
  for (int i = 0; i < 14; ++i) {  // 14 frames: 112 ticks, 0.467 s
    next_frame(b);
    s = sense(b, kShoot, &s);
  }
  EXPECT_FALSE(s.robot_stuck);
  next_frame(b);  // 120 ticks: 0.5 s
  s = sense(b, kShoot, &s);
  EXPECT_TRUE(s.robot_stuck);
  robot_of(b).vel_mps = {0.2, 0.0};
  next_frame(b);
  s = sense(b, kShoot, &s);
  EXPECT_FALSE(s.robot_stuck);
  EXPECT_FALSE(s.slow_since);
}

TEST(BallSensorsTest, DistanceFromTheWalls) {
  auto b = belief_with({0.0, 1.0}, 0.0, Vec2{1.3, 0.0});
  const BallSensors s = sense(b, kShoot);
  EXPECT_NEAR(s.robot_distance_from_wall_m, 0.15, kTol);
  // In front of the goal mouth the goal's back wall, 180 mm behind the line, counts.
  EXPECT_NEAR(s.ball_distance_from_wall_m, 0.1 + 0.18, kTol);
  b.ball.pos_m = {1.3, 0.5};
  EXPECT_NEAR(sense(b, kShoot).ball_distance_from_wall_m, 0.1, kTol);
}

TEST(BallSensorsTest, TheGoalieClearsAlongGoalThroughBall) {
  auto b = belief_with({-1.3, 0}, 0.0, Vec2{-1.25, 0.2});
  SkillRequest r;
  r.machine = Machine::kGoalie;
  // Our goal (-1.4, 0) to the ball is (0.15, 0.2), unit (0.6, 0.8); 1 m past the ball.
  const BallSensors s = sense(b, r);
  ASSERT_TRUE(s.aim_target_m);
  EXPECT_NEAR(s.aim_target_m->x, -1.25 + 0.6, kTol);
  EXPECT_NEAR(s.aim_target_m->y, 0.2 + 0.8, kTol);
}

}  // namespace
}  // namespace stp::skills

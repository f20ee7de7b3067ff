// The robot hardware (sim/robot.cpp): velocity servo and its limits, watchdog, kicker (speed,
// only from the plate, recharge) and dribbler (keeps the ball at 1 m/s, loses it in a fast spin).
#include "sim/robot.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim_fixture.h"

namespace sim {
namespace {

using wire::TeamColour;
using wire::Vec2;
constexpr TeamColour kYellow = TeamColour::kYellow;

wire::RadioPacket velocity(double vx, double vy, double omega) {
  return {.robot_id = 0, .vx_mps = vx, .vy_mps = vy, .omega_radps = omega};
}

class RobotTest : public ::testing::Test {
 protected:
  RobotTest() : config(testing::lossless_config()), world(config, 7) {
    world.place_ball({1.2, 1.0}, {});  // out of the way unless a test places it
    world.start_running();
  }
  RobotTruth robot() const { return world.robot(kYellow, 0)->truth(); }

  WorldConfig config;
  World world;
};

TEST_F(RobotTest, ServoReachesTheCommandedRobotFrameVelocityWithinItsAccelerationLimit) {
  world.place_robot(kYellow, 0, {0.0, -0.8}, std::numbers::pi / 2);  // facing +y
  double max_accel = 0.0;
  Vec2 last{};
  testing::drive_for(world, kYellow, velocity(1.5, 0.0, 0.0), 1.0, [&](const World& w) {
    const Vec2 v = w.robot(kYellow, 0)->truth().vel_mps;
    max_accel = std::max(max_accel, (v - last).norm() * w.rate().hz);
    last = v;
  });
  const RobotTruth t = robot();
  EXPECT_NEAR(t.vel_mps.x, 0.0, 0.01);  // robot frame forward is world +y here
  EXPECT_NEAR(t.vel_mps.y, 1.5, 0.01);
  EXPECT_LE(max_accel, config.robot.max_accel_mps2 * 1.01);
}

TEST_F(RobotTest, ServoClampsSpeedAndTurnRate) {
  world.place_robot(kYellow, 0, {-1.2, 0.0}, 0.0);
  testing::drive_for(world, kYellow, velocity(5.0, 0.0, 0.0), 0.9);
  EXPECT_NEAR(robot().vel_mps.norm(), config.robot.max_speed_mps, 0.01);
  testing::drive_for(world, kYellow, velocity(0.0, 0.0, 30.0), 1.0);
  EXPECT_NEAR(robot().omega_radps, config.robot.max_omega_radps, 0.01);
  EXPECT_NEAR(robot().vel_mps.norm(), 0.0, 0.01);
}

TEST_F(RobotTest, WatchdogStopsARobotWhoseCommandsStop) {
  world.place_robot(kYellow, 0, {-1.0, 0.0}, 0.0);
  testing::drive_for(world, kYellow, velocity(1.0, 0.0, 0.0), 0.6);
  ASSERT_NEAR(robot().vel_mps.x, 1.0, 0.01);
  // No more packets: the command is held for the watchdog time, then the robot brakes.
  testing::run_for(world, config.robot.watchdog_s - 0.03);
  EXPECT_NEAR(robot().vel_mps.x, 1.0, 0.01);
  testing::run_for(world, 0.03 + 1.0 / config.robot.max_accel_mps2 + 0.05);
  EXPECT_NEAR(robot().vel_mps.norm(), 0.0, 1e-3);
}

TEST_F(RobotTest, KickFromTheFrontGivesTheCommandedSpeed) {
  world.place_robot(kYellow, 0, {0.0, 0.0}, 0.0);
  world.place_ball(testing::ball_on_front(config, {0.0, 0.0}, 0.0), {});
  wire::RadioPacket kick = velocity(0, 0, 0);
  kick.kick_speed_mps = 3.8;
  world.send_radio(kYellow, {kick});
  double top_speed = 0.0;
  for (int i = 0; i < 20; ++i) {
    world.step();
    top_speed = std::max(top_speed, world.truth().ball.vel_mps.norm());
  }
  EXPECT_GE(top_speed, 3.5);
  EXPECT_LE(top_speed, 4.0);
  EXPECT_NEAR(top_speed, 3.8, 0.02);
  EXPECT_GT(world.truth().ball.vel_mps.x, 3.5);
  EXPECT_EQ(world.robot(kYellow, 0)->kicks(), 1);
}

TEST_F(RobotTest, KickSpeedIsClampedToTheKickerMaximum) {
  world.place_robot(kYellow, 0, {0.0, 0.0}, 0.0);
  world.place_ball(testing::ball_on_front(config, {0.0, 0.0}, 0.0), {});
  wire::RadioPacket kick = velocity(0, 0, 0);
  kick.kick_speed_mps = 9.0;
  world.send_radio(kYellow, {kick});
  double top_speed = 0.0;
  for (int i = 0; i < 20; ++i) {
    world.step();
    top_speed = std::max(top_speed, world.truth().ball.vel_mps.norm());
  }
  EXPECT_LE(top_speed, config.robot.kick_speed_max_mps);
  EXPECT_GT(top_speed, config.robot.kick_speed_max_mps - 0.05);
}

TEST_F(RobotTest, KickWhenTheBallIsNotOnThePlateDoesNothing) {
  world.place_robot(kYellow, 0, {0.0, 0.0}, 0.0);
  // Beside the robot, touching its round side, and then 5 cm in front of the plate.
  for (Vec2 ball : {Vec2{0.0, 0.12}, Vec2{0.0 + 0.075 + 0.0215 + 0.05, 0.0}}) {
    world.place_ball(ball, {});
    wire::RadioPacket kick = velocity(0, 0, 0);
    kick.kick_speed_mps = 4.0;
    testing::drive_for(world, kYellow, kick, 0.3);
    EXPECT_LT(world.truth().ball.vel_mps.norm(), 1e-6);
    EXPECT_EQ(world.robot(kYellow, 0)->kicks(), 0);
  }
}

TEST_F(RobotTest, KickerRespectsItsRechargeTime) {
  world.place_robot(kYellow, 0, {-0.5, 0.0}, 0.0);
  wire::RadioPacket kick = velocity(0, 0, 0);
  kick.kick_speed_mps = 3.5;
  world.place_ball(testing::ball_on_front(config, {-0.5, 0.0}, 0.0), {});
  testing::drive_for(world, kYellow, kick, 0.1);
  ASSERT_EQ(world.robot(kYellow, 0)->kicks(), 1);
  const wire::Time kicked_at = world.now();
  // Ball back on the plate at once: no kick until the capacitor has recharged.
  world.place_ball(testing::ball_on_front(config, {-0.5, 0.0}, 0.0), {});
  wire::Time second_kick{-1};
  testing::drive_for(world, kYellow, kick, 1.0, [&](const World& w) {
    if (second_kick.tick < 0 && w.robot(kYellow, 0)->kicks() == 2) second_kick = w.now();
  });
  ASSERT_GE(second_kick.tick, 0);
  const double gap_s = world.rate().seconds(second_kick - kicked_at);
  EXPECT_GE(gap_s, config.robot.kick_recharge_s - 0.1);  // the first kick tick precedes kicked_at
  EXPECT_LE(gap_s, config.robot.kick_recharge_s + 0.02);
}

// Distance from the ball's edge to the robot's front plate, in the robot frame.
double ball_gap_to_front(const World& w) {
  const Robot& r = *w.robot(kYellow, 0);
  const Vec2 b = r.to_robot_frame(w.truth().ball.pos_m);
  return b.x - w.config().ball.radius_m - w.config().robot.front_distance_m;
}

TEST_F(RobotTest, DribblerKeepsTheBallWhileDrivingAtOneMetrePerSecond) {
  world.place_robot(kYellow, 0, {-1.0, 0.0}, 0.0);
  world.place_ball(testing::ball_on_front(config, {-1.0, 0.0}, 0.0), {});
  wire::RadioPacket carry = velocity(1.0, 0.0, 0.0);
  carry.dribble = true;
  double worst_gap = 0.0;
  testing::drive_for(world, kYellow, carry, 1.5, [&](const World& w) {
    worst_gap = std::max(worst_gap, ball_gap_to_front(w));
  });
  // Then brake to a stop with the dribbler still on.
  wire::RadioPacket brake = velocity(0.0, 0.0, 0.0);
  brake.dribble = true;
  testing::drive_for(world, kYellow, brake, 0.8, [&](const World& w) {
    worst_gap = std::max(worst_gap, ball_gap_to_front(w));
  });
  EXPECT_LT(worst_gap, config.robot.dribbler_reach_m);
  EXPECT_TRUE(world.robot(kYellow, 0)->ball_on_front(world.ball(), config.robot.dribbler_reach_m));
  EXPECT_GT(world.truth().ball.pos_m.x, 0.2);  // it travelled with the robot
}

TEST_F(RobotTest, DribblerKeepsTheBallInAGentleTurn) {
  world.place_robot(kYellow, 0, {-1.0, -0.5}, 0.0);
  world.place_ball(testing::ball_on_front(config, {-1.0, -0.5}, 0.0), {});
  wire::RadioPacket turn = velocity(0.8, 0.0, 1.5);
  turn.dribble = true;
  testing::drive_for(world, kYellow, turn, 1.5);
  EXPECT_TRUE(world.robot(kYellow, 0)->ball_on_front(world.ball(), config.robot.dribbler_reach_m));
}

TEST_F(RobotTest, SpinningAtFullRateLosesTheBall) {
  world.place_robot(kYellow, 0, {0.0, 0.0}, 0.0);
  world.place_ball(testing::ball_on_front(config, {0.0, 0.0}, 0.0), {});
  wire::RadioPacket spin = velocity(0.0, 0.0, config.robot.max_omega_radps);
  spin.dribble = true;
  testing::drive_for(world, kYellow, spin, 1.5);
  EXPECT_FALSE(world.robot(kYellow, 0)->ball_on_front(world.ball(), config.robot.dribbler_reach_m));
  EXPECT_GT((world.truth().ball.pos_m - robot().pos_m).norm(), 0.15);
}

}  // namespace
}  // namespace sim

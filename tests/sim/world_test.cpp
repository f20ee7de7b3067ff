// The world's tick (sim/world.cpp): the walls and goal boxes contain the ball, radio latency
// holds inside the full tick, and the same seed replays the same world exactly.
#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_fixture.h"

namespace sim {
namespace {

using wire::TeamColour;
using wire::Vec2;

bool inside_walls_or_goal(const wire::FieldGeometry& f, Vec2 p) {
  const bool in_field = std::abs(p.x) <= f.half_length() && std::abs(p.y) <= f.half_width();
  const bool in_goal =
      std::abs(p.x) <= f.half_length() + f.goal_depth_m && std::abs(p.y) <= f.goal_width_m / 2;
  return in_field || in_goal;
}

TEST(WorldTest, WallsKeepAFastBallOnTheField) {
  WorldConfig config = testing::lossless_config();
  config.ball.restitution = 0.9;  // many bounces, so every wall and corner is hit
  World world(config, 3);
  world.place_ball({0.3, 0.2}, {3.0, 2.2});
  world.start_running();
  int bounces = 0;
  Vec2 last_v = world.truth().ball.vel_mps;
  for (int i = 0; i < world.rate().ticks(6.0); ++i) {
    world.step();
    const BallTruth b = world.truth().ball;
    ASSERT_TRUE(inside_walls_or_goal(config.field, b.pos_m)) << b.pos_m.x << " " << b.pos_m.y;
    if (b.vel_mps.x * last_v.x < 0 || b.vel_mps.y * last_v.y < 0) ++bounces;
    last_v = b.vel_mps;
  }
  EXPECT_GE(bounces, 3);
}

TEST(WorldTest, BallInTheGoalStopsAgainstTheBackWall) {
  WorldConfig config = testing::lossless_config();
  World world(config, 3);
  world.place_ball({1.0, 0.1}, {3.0, 0.0});
  world.start_running();
  world.inject_referee(wire::RefereeCommand::kStop);  // no goal: the referee would take the ball
  double max_x = 0.0;
  for (int i = 0; i < world.rate().ticks(1.0); ++i) {
    world.step();
    max_x = std::max(max_x, world.truth().ball.pos_m.x);
  }
  const wire::FieldGeometry& f = config.field;
  EXPECT_GT(max_x, f.half_length() + config.ball.radius_m);  // wholly over the line
  EXPECT_LE(max_x, f.half_length() + f.goal_depth_m - config.ball.radius_m + 0.002);
}

// A ball found inside a robot after a step (squeezed in at a corner or through a seam of the
// hull) is put back outside it, the nearer way: by the flat front, or round the body.
TEST(WorldTest, ABallInsideARobotIsPutBackOutside) {
  const WorldConfig config = testing::lossless_config();
  const double r = config.robot.radius_m, front = config.robot.front_distance_m;
  struct Case {
    wire::Vec2 rel;  // the ball in the robot's frame
    int side;        // +1 out by the front, -1 round the back, 0 either
  };
  for (const Case c : {Case{{0.06, 0.01}, 1}, Case{{-0.05, 0.03}, -1}, Case{{0.0, 0.0}, 0}}) {
    World world(config, 3);
    world.place_robot(TeamColour::kBlue, 2, {0.2, 0.1}, 0.7);
    world.place_ball(wire::Vec2{0.2, 0.1} + c.rel.rotated(0.7), {});
    world.inject_referee(wire::RefereeCommand::kStop);
    for (int i = 0; i < 3; ++i) world.step();
    const WorldTruth t = world.truth();
    const RobotTruth& robot = t.robots.front();
    const wire::Vec2 rel = (t.ball.pos_m - robot.pos_m).rotated(-robot.theta_rad);
    EXPECT_TRUE(rel.norm() >= r || rel.x >= front) << rel.x << " " << rel.y;
    if (c.side != 0) {
      EXPECT_GT(rel.x * c.side, 0.0);
    }
  }
}

TEST(WorldTest, RadioCommandActsExactlyAfterTheLatency) {
  World world(testing::lossless_config(), 3);
  world.place_ball({1.0, 1.0}, {});
  world.place_robot(TeamColour::kBlue, 2, {0.0, 0.0}, 0.0);
  world.start_running();
  const std::int64_t latency = world.radio(TeamColour::kBlue).latency_ticks();
  world.send_radio(TeamColour::kBlue, {{.robot_id = 2, .vx_mps = 1.0}});
  for (std::int64_t i = 0; i < latency; ++i) {
    world.step();
    EXPECT_EQ(world.robot(TeamColour::kBlue, 2)->truth().vel_mps.norm(), 0.0) << i;
  }
  world.step();
  EXPECT_GT(world.robot(TeamColour::kBlue, 2)->truth().vel_mps.x, 0.0);
}

std::vector<WorldTruth> play(std::uint64_t seed, double loss) {
  WorldConfig config;
  config.radio.loss_rate = loss;
  World world(config, seed);
  for (TeamColour team : wire::kBothTeams) {
    for (int id = 0; id < 5; ++id) {
      const double side = team == TeamColour::kYellow ? -1.0 : 1.0;
      world.place_robot(team, id, {side * 0.4, -0.5 + 0.25 * id}, side > 0 ? 3.1 : 0.0);
    }
  }
  world.place_ball({0.0, 0.05}, {});
  world.start_running();
  std::vector<WorldTruth> frames;
  for (int i = 0; i < world.rate().ticks(2.0); ++i) {
    if (world.now().tick % world.camera_period_ticks() == 0) {
      for (TeamColour team : wire::kBothTeams) {
        std::vector<wire::RadioPacket> packets;
        for (int id = 0; id < 5; ++id) {
          const bool yellow = team == TeamColour::kYellow;
          packets.push_back({.robot_id = id,
                             .vx_mps = 1.5,
                             .omega_radps = yellow ? 1.0 : -1.0,
                             .kick_speed_mps = 3.5,
                             .dribble = id % 2 == 0});
        }
        world.send_radio(team, packets);
      }
      frames.push_back(world.truth());
    }
    world.step();
  }
  return frames;
}

bool same(const std::vector<WorldTruth>& a, const std::vector<WorldTruth>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!(a[i].ball == b[i].ball) || a[i].robots != b[i].robots) return false;
  }
  return true;
}

TEST(WorldTest, SameSeedReplaysExactly) {
  EXPECT_TRUE(same(play(11, 0.2), play(11, 0.2)));
}

TEST(WorldTest, DifferentSeedWithRadioLossDiffers) {
  EXPECT_FALSE(same(play(11, 0.2), play(12, 0.2)));
  EXPECT_TRUE(same(play(11, 0.0), play(12, 0.0)));  // without loss nothing random remains
}

}  // namespace
}  // namespace sim

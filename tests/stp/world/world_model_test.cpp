// The world model (stp/world/world_model.cpp): tracking's world-frame estimate turned into the
// team frame (a blue team in the first half, a yellow team after the second half starts), the
// belief's other fields, the ball proximity, and the game state fed with the team-frame ball.
#include "stp/world/world_model.h"

#include <gtest/gtest.h>

#include <numbers>

namespace stp::world {
namespace {

using sim::wire::RefereeCommand;
using sim::wire::TeamColour;
using sim::wire::Time;
using sim::wire::Vec2;
using tracking::TrackedWorld;

TrackedWorld sample_world() {
  TrackedWorld w;
  w.time = Time{480};
  w.ball.valid = true;
  w.ball.seen = false;
  w.ball.age_s = 0.1;
  w.ball.pos_m = {1.0, 0.5};
  w.ball.vel_mps = {2.0, -1.0};
  w.ball.pos_cov_m2 = {1e-4, 2e-5, 3e-4};
  w.ball.vel_cov_m2ps2 = {1e-2, -2e-3, 3e-2};
  w.ball.on_dribbler_of = tracking::RobotRef{tracking::Side::kOwn, 3};
  w.own.push_back({.id = 1,
                   .pos_m = {-1.0, 0.0},
                   .theta_rad = 0.25,
                   .vel_mps = {0.5, 0.0},
                   .omega_radps = 1.5,
                   .pos_std_m = 0.004,
                   .seen = true,
                   .age_s = 0.0});
  tracking::OwnRobotBelief three;
  three.id = 3;
  three.pos_m = {0.9, 0.5};
  three.seen = true;
  w.own.push_back(three);
  w.opponents.push_back({.track_id = 7,
                         .pos_m = {1.2, 0.5},
                         .vel_mps = {0.0, 1.0},
                         .pos_std_m = 0.006,
                         .seen = true,
                         .age_s = 0.0});
  tracking::OpponentBelief nine;
  nine.track_id = 9;
  nine.pos_m = {-1.0, -1.0};
  nine.seen = true;
  w.opponents.push_back(nine);
  return w;
}

TEST(WorldModelTest, YellowInTheFirstHalfKeepsTheWorldFrame) {
  WorldModel model(TeamColour::kYellow, {});
  const Belief& b =
      model.update(sample_world(), TeamFrame::first_half(TeamColour::kYellow), 1.0 / 30);
  EXPECT_EQ(b.ball.pos_m, (Vec2{1.0, 0.5}));
  EXPECT_EQ(b.ball.vel_mps, (Vec2{2.0, -1.0}));
  ASSERT_EQ(b.own.size(), 2u);
  EXPECT_EQ(b.own[0].pos_m, (Vec2{-1.0, 0.0}));
  EXPECT_DOUBLE_EQ(b.own[0].theta_rad, 0.25);
  EXPECT_EQ(b.opponents[0].vel_mps, (Vec2{0.0, 1.0}));
}

TEST(WorldModelTest, BlueTeamSeesTheFieldTurnedByHalfATurn) {
  WorldModel model(TeamColour::kBlue, {});
  const Belief& b = model.update(sample_world(), TeamFrame::first_half(TeamColour::kBlue), 0.04);
  // Blue defends world +x in the first half: its frame is the world turned by pi.
  EXPECT_EQ(b.ball.pos_m, (Vec2{-1.0, -0.5}));
  EXPECT_EQ(b.ball.vel_mps, (Vec2{-2.0, 1.0}));
  // R C R^T with R = -I is C.
  EXPECT_EQ(b.ball.pos_cov_m2, (tracking::Cov2{1e-4, 2e-5, 3e-4}));
  EXPECT_EQ(b.ball.vel_cov_m2ps2, (tracking::Cov2{1e-2, -2e-3, 3e-2}));
  ASSERT_EQ(b.own.size(), 2u);
  const OwnRobot& r = b.own[0];
  EXPECT_EQ(r.id, 1);
  EXPECT_EQ(r.pos_m, (Vec2{1.0, -0.0}));
  EXPECT_NEAR(r.theta_rad, 0.25 - std::numbers::pi, 1e-12);  // wrapped into (-pi, pi]
  EXPECT_EQ(r.vel_mps, (Vec2{-0.5, -0.0}));
  EXPECT_DOUBLE_EQ(r.omega_radps, 1.5);  // a half turn keeps the sense of rotation
  EXPECT_DOUBLE_EQ(r.pos_std_m, 0.004);
  ASSERT_EQ(b.opponents.size(), 2u);
  EXPECT_EQ(b.opponents[0].track_id, 7);
  EXPECT_EQ(b.opponents[0].pos_m, (Vec2{-1.2, -0.5}));
  EXPECT_EQ(b.opponents[0].vel_mps, (Vec2{-0.0, -1.0}));
  EXPECT_DOUBLE_EQ(b.opponents[0].pos_std_m, 0.006);
}

TEST(WorldModelTest, YellowIsTurnedAfterTheSecondHalfStarts) {
  WorldModel model(TeamColour::kYellow, {});
  TeamFrame frame = TeamFrame::first_half(TeamColour::kYellow);
  model.on_referee(RefereeCommand::kSecondHalf, Time{10});
  frame.on_referee(RefereeCommand::kSecondHalf);
  const Belief& b = model.update(sample_world(), frame, 1.0 / 30);
  EXPECT_EQ(b.ball.pos_m, (Vec2{-1.0, -0.5}));
  EXPECT_EQ(b.own[1].pos_m, (Vec2{-0.9, -0.5}));
  EXPECT_NEAR(b.own[1].theta_rad, std::numbers::pi, 1e-12);
  EXPECT_EQ(b.game.half, 2);
}

TEST(WorldModelTest, FillsTheBeliefsOtherFields) {
  WorldModelConfig config;
  config.robot_radius_m = 0.08;
  config.ball_radius_m = 0.02;
  config.goalie_id = 4;
  config.rate = sim::wire::TickRate{120};
  sim::wire::FieldGeometry field;
  field.length_m = 4.0;
  WorldModel model(TeamColour::kYellow, field, config);
  const Belief& b = model.update(sample_world(), TeamFrame::first_half(TeamColour::kYellow), 0.05);
  EXPECT_EQ(b.time, Time{480});
  EXPECT_DOUBLE_EQ(b.time_s(), 4.0);  // 480 ticks at 120 Hz
  EXPECT_DOUBLE_EQ(b.dt_s, 0.05);
  EXPECT_EQ(b.field, field);
  EXPECT_DOUBLE_EQ(b.robot_radius_m, 0.08);
  EXPECT_DOUBLE_EQ(b.ball_radius_m, 0.02);
  EXPECT_EQ(b.goalie_id, 4);
  EXPECT_TRUE(b.ball.valid);
  EXPECT_FALSE(b.ball.seen);
  EXPECT_DOUBLE_EQ(b.ball.age_s, 0.1);
  EXPECT_EQ(b.ball.on_dribbler_of, (tracking::RobotRef{tracking::Side::kOwn, 3}));
  EXPECT_EQ(&model.belief(), &b);
}

TEST(WorldModelTest, ProximityNamesTheClosestRobotOfEachSide) {
  WorldModel model(TeamColour::kYellow, {});
  const Belief& b =
      model.update(sample_world(), TeamFrame::first_half(TeamColour::kYellow), 1.0 / 30);
  // Ball at (1.0, 0.5): own 3 at 0.1 m, own 1 at 2.06 m; opponent 7 at 0.2 m, 9 at 2.5 m.
  EXPECT_EQ(b.proximity.closest_own_id, 3);
  EXPECT_NEAR(b.proximity.closest_own_m, 0.1, 1e-12);
  EXPECT_EQ(b.proximity.closest_opponent_track, 7);
  EXPECT_NEAR(b.proximity.closest_opponent_m, 0.2, 1e-12);
}

TEST(WorldModelTest, NoBallMeansNoProximity) {
  WorldModel model(TeamColour::kYellow, {});
  TrackedWorld w = sample_world();
  w.ball = {};
  const Belief& b = model.update(w, TeamFrame::first_half(TeamColour::kYellow), 1.0 / 30);
  EXPECT_FALSE(b.proximity.closest_own_id.has_value());
  EXPECT_FALSE(b.proximity.closest_opponent_track.has_value());
}

TEST(WorldModelTest, TheGameStateSeesTheKickInTheTeamFrame) {
  WorldModel model(TeamColour::kBlue, {});
  const TeamFrame frame = TeamFrame::first_half(TeamColour::kBlue);
  model.on_referee(RefereeCommand::kStop, Time{0});
  model.on_referee(RefereeCommand::kKickoffBlue, Time{1});
  EXPECT_TRUE(model.belief().game.is(Restart::kKickoff, true));  // seen before the next frame
  model.on_referee(RefereeCommand::kReady, Time{2});
  TrackedWorld w = sample_world();
  w.ball.pos_m = {0.0, 0.0};
  w.time = Time{8};
  model.update(w, frame, 1.0 / 30);
  EXPECT_EQ(model.belief().game.ready_ball_m, (Vec2{-0.0, -0.0}));
  w.ball.pos_m = {-0.1, 0.0};  // world -x: blue kicks towards the yellow goal
  w.time = Time{16};
  const Belief& b = model.update(w, frame, 1.0 / 30);
  EXPECT_EQ(b.game.run, RunState::kRunning);
  EXPECT_EQ(b.game.since, Time{16});
  EXPECT_EQ(model.game(), b.game);
}

}  // namespace
}  // namespace stp::world

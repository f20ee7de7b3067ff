// The team's surface (stp/team.h, DESIGN.md section 3): a setup frame calibrates and sends
// nothing; a frame of play goes through vision, tracking and thinking in one call that returns
// the packets and the frame's detections, with a hook between vision and the rest; the reduced
// perception mode takes detections and hands them back; TeamProbe reads the belief.
#include "stp/team.h"

#include <gtest/gtest.h>

#include "sim/camera_link.h"
#include "sim/world.h"
#include "stp/team_probe.h"

namespace stp {
namespace {

using sim::wire::TeamColour;

sim::WorldConfig no_drops() {
  sim::WorldConfig c;
  c.camera.drop_rate = 0.0;
  return c;
}

struct Fixture {
  sim::WorldConfig config = no_drops();
  sim::World world{config, 5};

  explicit Fixture(sim::CameraOutput output) {
    world.place_robot(TeamColour::kYellow, 0, {-1.0, 0.3}, 0.0);
    world.place_robot(TeamColour::kYellow, 1, {0.5, -0.4}, 1.0);
    world.place_robot(TeamColour::kBlue, 0, {1.2, 0.2}, 3.0);
    world.place_ball({0.2, 0.1}, {});
    world.attach_camera(TeamColour::kYellow, output, sim::DetectionNoise{});
  }

  TeamConfig team_config(bool acts) const {
    TeamConfig c;
    c.vision.pattern = config.camera.patterns[sim::wire::index(TeamColour::kYellow)];
    c.robots = config.robots_per_team;
    c.acts = acts;
    return c;
  }

  Team team(bool acts) const {
    return Team(team_config(acts), TeamColour::kYellow, config.field, world.rate(),
                sim::wire::RandomStream(5, "yellow/decisions"));
  }

  sim::CameraDelivery next_frame() {
    sim::CameraLink& camera = *world.camera(TeamColour::kYellow);
    const sim::WorldTruth truth = world.truth();
    EXPECT_TRUE(camera.capture(truth, 0));
    std::optional<sim::CameraDelivery> d = camera.take_arrived(truth.now + camera.latency_ticks());
    EXPECT_TRUE(d);
    return std::move(*d);
  }
};

TEST(TeamTest, ASetupFrameCalibratesTheCameraAndSendsNothing) {
  Fixture f(sim::CameraOutput::kPixels);
  Team team = f.team(true);
  EXPECT_FALSE(team.report().calibration);
  std::optional<sim::wire::CameraFrame> setup =
      f.world.camera(TeamColour::kYellow)->setup_frame(f.world.now());
  ASSERT_TRUE(setup);
  const FrameResult r = team.on_frame(*setup, f.world.now());
  EXPECT_TRUE(r.packets.empty());
  EXPECT_TRUE(r.detections.balls.empty());
  ASSERT_TRUE(team.report().calibration);
  EXPECT_EQ(team.report().calibration->status, vision::CalibrationStatus::kOk);
  EXPECT_LT(team.report().calibration->rms_px, 1.0);
  EXPECT_EQ(team.report().frames, 0);  // calibration is not a frame of play
}

TEST(TeamTest, AFrameOfPlayReturnsPacketsAndDetectionsWithTheVisionHookBetween) {
  Fixture f(sim::CameraOutput::kPixels);
  Team team = f.team(true);
  team.on_frame(*f.world.camera(TeamColour::kYellow)->setup_frame(f.world.now()), f.world.now());
  team.on_referee(sim::wire::RefereeCommand::kForceStart);
  const sim::CameraDelivery d = f.next_frame();
  int hooks = 0;
  const FrameResult r = team.on_frame(d.frame, d.truth.now, [&] { ++hooks; });
  EXPECT_EQ(hooks, 1);
  EXPECT_EQ(r.packets.size(), 5u);  // one per robot of an acting team
  ASSERT_EQ(r.detections.balls.size(), 1u);
  EXPECT_NEAR(r.detections.balls[0].pos_m.x, 0.2, 0.01);
  EXPECT_EQ(r.detections.own.size(), 2u);
  EXPECT_EQ(r.detections.opponents.size(), 1u);
  EXPECT_EQ(team.report().frames, 1);
  EXPECT_EQ(team.report().vision.balls, 1);
  EXPECT_EQ(team.report().vision.own, 2);
  const tracking::TrackedWorld belief = TeamProbe(team).belief(d.truth.now);
  ASSERT_TRUE(belief.ball.valid);
  EXPECT_NEAR(belief.ball.pos_m.y, 0.1, 0.01);
}

TEST(TeamTest, TheDetectionsModeSkipsVisionAndHandsTheDetectionsBack) {
  Fixture f(sim::CameraOutput::kDetections);
  Team team = f.team(false);
  const sim::CameraDelivery d = f.next_frame();
  const FrameResult r = team.on_frame(d.detections, d.truth.now);
  EXPECT_TRUE(r.packets.empty());  // an idle team perceives only
  EXPECT_EQ(r.detections, d.detections);
  EXPECT_EQ(team.report().vision.regions, 0);
  EXPECT_EQ(team.report().vision.own, static_cast<int>(d.detections.own.size()));
  EXPECT_EQ(team.report().vision.opponents, 1);
  EXPECT_EQ(team.report().frames, 1);
}

}  // namespace
}  // namespace stp

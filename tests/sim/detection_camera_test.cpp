// The reduced perception mode (sim/detection_camera.cpp): noise of the configured size, own
// robots with ids and headings, opponents without, drops, and the ball hidden exactly where
// the rendered camera hides it.
#include "sim/detection_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/camera.h"
#include "sim_fixture.h"

namespace sim {
namespace {

using wire::TeamColour;
using wire::Vec2;

class DetectionCameraTest : public ::testing::Test {
 protected:
  DetectionCamera camera(std::uint64_t seed = 1) const {
    return DetectionCamera(config.camera, DetectionNoise{}, config.robot, config.ball,
                           TeamColour::kBlue, wire::RandomStream(seed, "blue/camera"));
  }
  WorldTruth scene() const {
    WorldTruth t;
    t.ball.pos_m = {0.3, 0.2};
    t.robots = {{TeamColour::kYellow, 0, {-0.5, 0.0}, 0.0, {}, 0.0},
                {TeamColour::kBlue, 3, {0.6, -0.4}, 2.0, {}, 0.0}};
    return t;
  }
  WorldConfig config;
};

TEST_F(DetectionCameraTest, ReportsOwnRobotsWithIdsAndOpponentsWithout) {
  config.camera.drop_rate = 0.0;
  DetectionCamera cam = camera();
  const auto d = cam.capture(scene(), 0);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->own.size(), 1u);
  EXPECT_EQ(d->own[0].id, 3);
  ASSERT_TRUE(d->own[0].theta_rad);
  ASSERT_EQ(d->opponents.size(), 1u);
  EXPECT_FALSE(d->opponents[0].id);
  EXPECT_FALSE(d->opponents[0].theta_rad);
  ASSERT_EQ(d->balls.size(), 1u);
}

TEST_F(DetectionCameraTest, NoiseHasTheConfiguredSpread) {
  config.camera.drop_rate = 0.0;
  DetectionCamera cam = camera();
  double sum2_ball = 0, sum2_robot = 0, sum2_theta = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const auto d = *cam.capture(scene(), i);
    sum2_ball += (d.balls[0].pos_m - Vec2{0.3, 0.2}).squared_norm() / 2;
    sum2_robot += (d.own[0].pos_m - Vec2{0.6, -0.4}).squared_norm() / 2;
    sum2_theta += std::pow(*d.own[0].theta_rad - 2.0, 2);
  }
  EXPECT_NEAR(std::sqrt(sum2_ball / n), DetectionNoise{}.ball_sigma_m, 0.0001);
  EXPECT_NEAR(std::sqrt(sum2_robot / n), DetectionNoise{}.robot_sigma_m, 0.0001);
  EXPECT_NEAR(std::sqrt(sum2_theta / n), DetectionNoise{}.robot_theta_sigma_rad, 0.0005);
}

TEST_F(DetectionCameraTest, DropsFramesAtTheCameraRate) {
  config.camera.drop_rate = 0.05;
  DetectionCamera cam = camera();
  int dropped = 0;
  for (int i = 0; i < 4000; ++i) dropped += cam.capture(scene(), i) ? 0 : 1;
  EXPECT_NEAR(dropped, 200, 4 * std::sqrt(4000 * 0.05 * 0.95));
}

TEST_F(DetectionCameraTest, HidesTheBallWhereTheRenderedCameraDoes) {
  config.camera.drop_rate = 0.0;
  DetectionCamera cam = camera();
  Camera pixels(config.camera, config.field, config.robot, config.ball, TeamColour::kBlue,
                wire::RandomStream(1, "blue/camera"));
  wire::CameraFrame frame;
  auto orange_pixels = [&] {
    int n = 0;
    for (size_t i = 0; i + 3 < frame.uyvy.size(); i += 4) {
      n += (frame.uyvy[i] < 90 && frame.uyvy[i + 2] > 180) ? 2 : 0;
    }
    return n;
  };
  const Vec2 robot{1.0, 0.7};  // off the camera axis, where parallax matters
  for (double theta : {0.0, 1.5, 3.0, -2.0}) {
    WorldTruth t;
    t.robots = {{TeamColour::kYellow, 1, robot, theta, {}, 0.0}};
    t.ball.pos_m = testing::ball_on_front(config, robot, theta);
    pixels.render(t, frame);
    EXPECT_TRUE(cam.ball_hidden(t)) << theta;
    EXPECT_LT(orange_pixels(), 12) << theta;
    t.ball.pos_m = robot + Vec2{0.0, -0.16}.rotated(theta);
    pixels.render(t, frame);
    EXPECT_FALSE(cam.ball_hidden(t)) << theta;
    EXPECT_GT(orange_pixels(), 25) << theta;
  }
}

TEST_F(DetectionCameraTest, SameSeedGivesTheSameDetections) {
  DetectionCamera a = camera(4), b = camera(4), c = camera(5);
  const auto da = a.capture(scene(), 0), db = b.capture(scene(), 0), dc = c.capture(scene(), 0);
  EXPECT_EQ(da, db);
  EXPECT_NE(da, dc);
}

}  // namespace
}  // namespace sim

// The overhead camera renderer (sim/camera.cpp): objects appear where the camera model puts
// them, with their paints, a ball under a dribbler is hidden, noise has its configured size,
// frames drop at the configured rate, and the same stream renders the same image.
#include "sim/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sim_fixture.h"

namespace sim {
namespace {

using wire::TeamColour;
using wire::Vec2;

struct Pixel {
  int y, u, v;
};

Pixel at(const wire::CameraFrame& f, int u, int v) {
  const size_t i = (static_cast<size_t>(v) * f.width_px + u) * 2;
  const size_t pair = i & ~size_t{3};
  return {f.uyvy[i + 1], f.uyvy[pair], f.uyvy[pair + 2]};
}

struct Blob {
  int count = 0;
  double u = 0, v = 0;
};

Blob find(const wire::CameraFrame& f, const std::function<bool(Pixel)>& match) {
  Blob b;
  for (int v = 0; v < f.height_px; ++v) {
    for (int u = 0; u < f.width_px; ++u) {
      if (!match(at(f, u, v))) continue;
      ++b.count;
      b.u += u + 0.5;
      b.v += v + 0.5;
    }
  }
  if (b.count > 0) b.u /= b.count, b.v /= b.count;
  return b;
}

bool orange(Pixel p) {
  return p.u < 90 && p.v > 180;
}
bool yellow(Pixel p) {
  return p.y > 150 && p.u < 70 && p.v > 130 && p.v < 175;
}

class CameraTest : public ::testing::Test {
 protected:
  CameraTest() : config(testing::lossless_config()) {}
  Camera camera(TeamColour team = TeamColour::kYellow, std::uint64_t seed = 1) const {
    return Camera(config.camera, config.field, config.robot, config.ball, team,
                  wire::RandomStream(seed, "yellow/camera"));
  }
  WorldTruth scene(Vec2 ball, std::vector<RobotTruth> robots = {}) const {
    WorldTruth t;
    t.ball.pos_m = ball;
    t.robots = std::move(robots);
    return t;
  }
  WorldConfig config;
};

TEST_F(CameraTest, BallAppearsWhereTheModelProjectsIt) {
  Camera cam = camera();
  wire::CameraFrame frame;
  for (Vec2 ball : {Vec2{0.0, 0.0}, Vec2{1.2, -0.9}, Vec2{-1.3, 1.0}}) {
    cam.render(scene(ball), frame);
    const Blob b = find(frame, orange);
    const auto expected = cam.model().project({ball.x, ball.y, config.ball.radius_m});
    ASSERT_GT(b.count, 20) << ball.x;
    EXPECT_NEAR(b.u, expected->u, 0.5);
    EXPECT_NEAR(b.v, expected->v, 0.5);
  }
}

TEST_F(CameraTest, RobotShowsItsCentreMarkerAtTheTopHeight) {
  Camera cam = camera();
  wire::CameraFrame frame;
  const Vec2 pos{1.0, 0.8};  // off axis: top and bottom project far apart
  cam.render(scene({-1.0, -1.0}, {{TeamColour::kYellow, 2, pos, 0.7, {}, 0.0}}), frame);
  const Blob b = find(frame, yellow);
  const auto top = cam.model().project({pos.x, pos.y, config.robot.height_m});
  const auto ground = cam.model().project({pos.x, pos.y, 0.0});
  ASSERT_GT(b.count, 20);
  EXPECT_NEAR(b.u, top->u, 0.5);
  EXPECT_NEAR(b.v, top->v, 0.5);
  EXPECT_GT(std::hypot(top->u - ground->u, top->v - ground->v), 3.0);  // parallax is real
}

TEST_F(CameraTest, BallOnTheDribblerIsHiddenAndABallBesideARobotIsNot) {
  Camera cam = camera();
  wire::CameraFrame frame;
  const Vec2 robot{0.6, 0.5};
  const Vec2 on_front = testing::ball_on_front(config, robot, 0.0);
  cam.render(scene(on_front, {{TeamColour::kBlue, 0, robot, 0.0, {}, 0.0}}), frame);
  EXPECT_LT(find(frame, orange).count, 3);
  cam.render(scene(robot + Vec2{0.0, 0.15}, {{TeamColour::kBlue, 0, robot, 0.0, {}, 0.0}}), frame);
  EXPECT_GT(find(frame, orange).count, 20);
}

TEST_F(CameraTest, FastBallIsSmearedAlongItsPath) {
  Camera cam = camera();
  wire::CameraFrame still, fast;
  WorldTruth t = scene({0.2, 0.1});
  cam.render(t, still);
  t.ball.vel_mps = {4.0, 0.0};
  cam.render(t, fast);
  auto extent = [](const wire::CameraFrame& f) {
    int lo = f.width_px, hi = 0;
    for (int v = 0; v < f.height_px; ++v)
      for (int u = 0; u < f.width_px; ++u)
        if (at(f, u, v).v > 150 && at(f, u, v).u < 110) lo = std::min(lo, u), hi = std::max(hi, u);
    return hi - lo;
  };
  EXPECT_GT(extent(fast), extent(still) + 3);
}

TEST_F(CameraTest, CarpetNoiseHasTheConfiguredSigma) {
  Camera cam = camera();
  wire::CameraFrame frame;
  cam.render(scene({-1.3, -1.0}), frame);
  // Pixels of open carpet around the image centre (away from the centre circle).
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 180; v < 300; ++v) {
    for (int u = 380; u < 460; ++u) {
      const double y = at(frame, u, v).y - cam.background()[(v * 640 + u) * 2 + 1];
      sum += y;
      sum2 += y * y;
      ++n;
    }
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sigma, config.camera.noise_y_sigma, 0.3);
  EXPECT_LT(std::abs(mean), 4 * config.camera.brightness_jitter_sigma);
}

TEST_F(CameraTest, FramesDropAtTheConfiguredRate) {
  config.camera.drop_rate = 0.05;
  Camera cam = camera();
  wire::CameraFrame frame;
  const WorldTruth t = scene({0, 0});
  const int n = 4000;
  int dropped = 0;
  for (int i = 0; i < n; ++i) dropped += cam.capture(t, i, frame) ? 0 : 1;
  const double sigma = std::sqrt(n * 0.05 * 0.95);
  EXPECT_NEAR(dropped, n * 0.05, 4 * sigma);
  EXPECT_EQ(cam.stats().dropped, dropped);
}

TEST_F(CameraTest, SameStreamRendersTheSameImageAndAnotherSeedDoesNot) {
  const WorldTruth t = scene({0.3, 0.2}, {{TeamColour::kYellow, 1, {0.5, 0.0}, 1.0, {}, 0.0}});
  wire::CameraFrame a, b, c;
  Camera cam_a = camera(TeamColour::kYellow, 5), cam_b = camera(TeamColour::kYellow, 5);
  Camera cam_c = camera(TeamColour::kYellow, 6);
  cam_a.render(t, a);
  cam_b.render(t, b);
  cam_c.render(t, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.uyvy, c.uyvy);
}

TEST_F(CameraTest, TheTwoTeamsCamerasDiffer) {
  const WorldTruth t = scene({0.3, 0.2});
  const Camera yellow = camera(TeamColour::kYellow), blue = camera(TeamColour::kBlue);
  const auto py = yellow.model().project({0.3, 0.2, 0.0});
  const auto pb = blue.model().project({0.3, 0.2, 0.0});
  EXPECT_GT(std::hypot(py->u - pb->u, py->v - pb->v), 2.0);
}

}  // namespace
}  // namespace sim

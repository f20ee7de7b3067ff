// The robot passes of the overhead camera (sim/camera.cpp) leave no hole: off the camera's axis
// a robot's image is its top swept toward its bottom, and the side pass, which skips what the
// top pass will cover, must still paint every pixel of the body the top leaves uncovered (the
// cap beyond the flat front, the edge of the top, the side). With every paint of the robot
// black and no noise, every pixel well inside that silhouette has exactly black chroma, and the
// carpet beyond the body and its housing is the background, byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/camera.h"
#include "sim_fixture.h"

namespace sim {
namespace {

using wire::TeamColour;
using wire::Vec2;

class CameraSilhouetteTest : public ::testing::Test {
 protected:
  CameraSilhouetteTest() : config(testing::lossless_config()) {
    config.camera.noise_y_sigma = 0;
    config.camera.noise_uv_sigma = 0;
    config.camera.brightness_jitter_sigma = 0;
    const Yuv black = config.camera.paints[static_cast<int>(wire::Paint::kBlack)];
    for (wire::Paint p : {wire::Paint::kYellow, wire::Paint::kBlue, wire::Paint::kPink,
                          wire::Paint::kLightGreen, wire::Paint::kCyan}) {
      config.camera.paints[static_cast<int>(p)] = black;
    }
  }
  WorldConfig config;
};

TEST_F(CameraSilhouetteTest, OffAxisRobotsAreSolidInsideAndLeaveTheCarpetOutside) {
  Camera cam(config.camera, config.field, config.robot, config.ball, TeamColour::kYellow,
             wire::RandomStream(1, "yellow/camera"));
  // Robots far off the axis (parallax of several pixels) at headings that put the flat front
  // toward, away from and across the parallax; the ball far away.
  const Vec2 places[] = {{-1.25, 0.0}, {1.2, 0.9}, {-1.1, -0.85}, {0.9, -0.9}};
  const double headings[] = {0.0, 1.0, 2.2, -2.7, 3.1, -0.6};
  wire::CameraFrame frame;
  int checked_inside = 0, checked_outside = 0;
  for (const Vec2 pos : places) {
    for (const double theta : headings) {
      WorldTruth t;
      t.ball.pos_m = {0.0, 0.0};
      t.robots = {{TeamColour::kBlue, 1, pos, theta, {}, 0.0}};
      cam.render(t, frame);
      const auto top = cam.model().project({pos.x, pos.y, config.robot.height_m});
      const auto bottom = cam.model().project({pos.x, pos.y, 0.0});
      const auto edge = cam.model().project({pos.x + config.robot.radius_m, pos.y, 0.0});
      ASSERT_TRUE(top && bottom && edge);
      const Vec2 a{top->u, top->v}, b{bottom->u, bottom->v};
      ASSERT_GT((b - a).norm(), 2.0);  // the side shows
      // The body's radius in the image, at the ground (the top's is larger, closer to the camera).
      const double radius_px = std::hypot(edge->u - bottom->u, edge->v - bottom->v);
      for (int v = 0; v < frame.height_px; ++v) {
        for (int u = 0; u < frame.width_px; u += 2) {
          // A UYVY pair's chroma belongs to both pixels: judge the pair by its two centres'
          // distances to the axis segment from the top's image to the bottom's.
          double nearest = 1e9, farthest = 0;
          for (int k = 0; k < 2; ++k) {
            const Vec2 p{u + k + 0.5, v + 0.5};
            const Vec2 ab = b - a;
            const double s = std::clamp((p - a).dot(ab) / ab.squared_norm(), 0.0, 1.0);
            const double d = (p - (a + ab * s)).norm();
            nearest = std::min(nearest, d), farthest = std::max(farthest, d);
          }
          const size_t i = (static_cast<size_t>(v) * frame.width_px + u) * 2;
          const std::uint8_t* q = &frame.uyvy[i];
          const std::uint8_t* bg = &cam.background()[i];
          if (farthest < radius_px - 2.0) {
            ++checked_inside;
            ASSERT_EQ(q[0], 128) << "U at " << u << "," << v << " theta " << theta;
            ASSERT_EQ(q[2], 128) << "V at " << u << "," << v << " theta " << theta;
          } else if (nearest > radius_px + 7.5 && nearest < radius_px + 12.0) {
            // Beyond the body and the housing (31 mm, about 5.5 pixels, past the body's edge).
            ++checked_outside;
            ASSERT_EQ(q[0], bg[0]) << "U at " << u << "," << v;
            ASSERT_EQ(q[2], bg[2]) << "V at " << u << "," << v;
          }
        }
      }
    }
  }
  EXPECT_GT(checked_inside, 4 * 6 * 250);
  EXPECT_GT(checked_outside, 4 * 6 * 150);
}

}  // namespace
}  // namespace sim

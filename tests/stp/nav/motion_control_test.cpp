// Synchronised two-axis translation and heading control (stp/nav/motion_control.h).
#include "stp/nav/motion_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::nav {
namespace {

using sim::wire::Vec2;

constexpr double kDt = 1.0 / 30.0;

TEST(MotionControlTest, AxesArriveTogether) {
  const MotionLimits limits;
  for (double v_w : {-1.5, -0.4, 0.3, 1.0}) {
    for (double d : {0.3, 1.0, 2.0}) {
      const AxisSplit s = synchronise_axes(d, 0.5, v_w, limits);
      EXPECT_GT(s.alpha_rad, 0.0);
      EXPECT_LT(s.alpha_rad, std::numbers::pi / 2);
      EXPECT_NEAR(s.time_u_s, s.time_w_s, 0.01 * s.time_u_s) << d << " " << v_w;
    }
  }
}

TEST(MotionControlTest, NoCrossVelocityGivesTheWholeBudgetToTheTarget) {
  const AxisSplit s = synchronise_axes(2.0, 0.0, 0.0, MotionLimits{});
  EXPECT_EQ(s.alpha_rad, 0.0);
  EXPECT_NEAR(s.time_u_s, 2.0 / 2.0 + 2.0 / 3.0, 1e-9);
}

TEST(MotionControlTest, WrapsAngles) {
  EXPECT_NEAR(wrap_angle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * std::numbers::pi / 2), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(std::numbers::pi), std::numbers::pi, 1e-12);
}

TEST(MotionControlTest, CommandIsInTheRobotFrame) {
  MotionState s;
  s.theta_rad = std::numbers::pi / 2;  // facing +y
  const MotionCommand c = motion_command(s, {{0.0, 1.0}, std::numbers::pi / 2}, {}, kDt);
  EXPECT_GT(c.vx_mps, 0.0);  // target straight ahead
  EXPECT_NEAR(c.vy_mps, 0.0, 1e-9);
  EXPECT_NEAR(c.world_vel_mps.x, 0.0, 1e-9);
  EXPECT_NEAR(c.world_vel_mps.y, 3.0 * kDt, 1e-9);  // one period of full acceleration
}

// A kinematic robot: velocity follows the world-frame command within the acceleration
// limit, in sub-steps; position and heading integrate.
struct Robot {
  MotionState s;
  void step(const MotionCommand& c, const MotionLimits& l) {
    constexpr int kSub = 8;
    const double h = kDt / kSub;
    for (int k = 0; k < kSub; ++k) {
      // The robot holds its robot-frame command while turning, as the simulator's robot does.
      const Vec2 wanted = Vec2{c.vx_mps, c.vy_mps}.rotated(s.theta_rad);
      Vec2 dv = wanted - s.vel_mps;
      const double n = dv.norm();
      if (n > l.max_accel_mps2 * h) dv = dv * (l.max_accel_mps2 * h / n);
      s.vel_mps += dv;
      s.omega_radps += std::clamp(c.omega_radps - s.omega_radps, -l.max_alpha_radps2 * h,
                                  l.max_alpha_radps2 * h);
      s.pos_m += s.vel_mps * h;
      s.theta_rad += s.omega_radps * h;
    }
  }
};

TEST(MotionControlTest, ReachesTheTargetAndStopsWithoutOvershoot) {
  const MotionLimits limits;
  struct Case {
    Vec2 start, vel, target;
    double theta, target_theta;
  };
  const Case cases[] = {
      {{-1.2, -0.9}, {0.0, 0.0}, {1.1, 0.8}, 0.0, 2.0},
      {{0.0, 0.0}, {1.5, 0.0}, {0.0, 1.0}, 1.0, -2.5},   // moving across the target direction
      {{0.5, 0.5}, {-1.0, -1.0}, {0.6, 0.4}, 3.0, 3.0},  // moving away, target close
      {{-1.0, 0.0}, {0.0, 0.0}, {-0.9, 0.0}, 0.0, 0.0},  // short hop: a triangle
  };
  for (const Case& c : cases) {
    Robot r{{c.start, c.vel, c.theta, 0.0}};
    const MotionTarget target{c.target, c.target_theta};
    const double predicted = motion_command(r.s, target, limits, kDt).time_to_position_s;
    double max_past = 0.0, arrival = -1.0;
    const Vec2 dir0 = c.target - c.start;
    for (int frame = 0; frame < 240; ++frame) {
      r.step(motion_command(r.s, target, limits, kDt), limits);
      const double err = (c.target - r.s.pos_m).norm();
      if (arrival < 0.0 && err < 0.02) arrival = (frame + 1) * kDt;
      // Overshoot: how far past the target along the initial direction, once arrived.
      if (arrival > 0.0 && dir0.norm() > 0.0) {
        max_past = std::max(max_past, (r.s.pos_m - c.target).dot(dir0 / dir0.norm()));
      }
      EXPECT_LE(r.s.vel_mps.norm(), limits.max_speed_mps + 1e-6);
    }
    EXPECT_LT((c.target - r.s.pos_m).norm(), 0.02);
    EXPECT_LT(r.s.vel_mps.norm(), 0.02);
    EXPECT_LT(max_past, 0.01);
    EXPECT_NEAR(wrap_angle(r.s.theta_rad - c.target_theta), 0.0, 0.02);
    ASSERT_GT(arrival, 0.0);
    // The prediction is the continuous optimum; commands come once a period.
    EXPECT_NEAR(arrival, predicted, 0.1 * predicted + 3 * kDt);
  }
}

}  // namespace
}  // namespace stp::nav

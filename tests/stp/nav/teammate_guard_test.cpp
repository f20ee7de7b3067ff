// Tests for braking before a teammate (stp/nav/teammate_guard.cpp) and its use by the
// navigator for planned moves.
#include "stp/nav/teammate_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stp/nav/navigator.h"

namespace stp::nav {
namespace {

constexpr double kDt = 1.0 / 30;

// Far from the teammate nothing changes. Close and on a collision course, the robot is slowed
// along its line to what stops at contact (v^2 <= 2 a d); passing beside the teammate, or
// leaving, it is not slowed; touching, it may not go on.
TEST(TeammateGuardTest, BrakesOnACollisionCourseOnlyAndStopsAtContact) {
  const Vec2 mate{0.0, 0.0};
  const double contact = 0.19, a = 1.5;
  EXPECT_NEAR(guard_circle({-1.0, 0.0}, {1.5, 0.0}, mate, contact, a, kDt).x, 1.5, 1e-12);
  const Vec2 head_on = guard_circle({-0.25, 0.0}, {1.5, 0.0}, mate, contact, a, kDt);
  EXPECT_GT(head_on.x, 0.0);
  EXPECT_LT(head_on.x, std::sqrt(2.0 * a * 0.06));
  EXPECT_NEAR(head_on.y, 0.0, 1e-12);
  const Vec2 oblique = guard_circle({-0.25, 0.0}, {1.5, 0.3}, mate, contact, a, kDt);
  EXPECT_NEAR(oblique.y / oblique.x, 0.2, 1e-9);  // slowed along its own line
  EXPECT_LT(oblique.norm(), 1.0);
  // Beside the teammate's line at 0.2 m: its line misses the contact circle.
  EXPECT_NEAR(guard_circle({-0.25, 0.2}, {1.5, 0.0}, mate, contact, a, kDt).x, 1.5, 1e-12);
  EXPECT_NEAR(guard_circle({-0.25, 0.0}, {-1.5, 0.0}, mate, contact, a, kDt).x, -1.5, 1e-12);
  EXPECT_NEAR(guard_circle({-0.18, 0.0}, {0.5, 0.1}, mate, contact, a, kDt).norm(), 0.0, 1e-12);
}

// Simulated as a point robot driven by its own commands: a robot sent straight through a
// teammate's place at full speed (no obstacle in its plan: the planner saw the teammate too
// late, as when a path is replanned at speed) stops short of the teammate instead of hitting it.
TEST(TeammateGuardTest, ARobotDrivingAtATeammateStopsBeforeContact) {
  const double r = 0.09;
  const TeammateGuardConfig config;
  Vec2 p{-1.0, 0.0}, v{2.0, 0.0};
  const std::vector<Vec2> mates{{0.0, 0.01}};
  double closest = 10.0;
  for (int i = 0; i < 90; ++i) {
    v = guard_teammates(p, {2.0, 0.0}, mates, r, 3.0, kDt, config);
    p = p + v * kDt;
    closest = std::min(closest, (p - mates[0]).norm());
  }
  EXPECT_GE(closest, 2.0 * r);
  EXPECT_LT(closest, 2.0 * r + 0.03);  // it still got there, braking late, not early
}

world::OwnRobot own_robot(int id, Vec2 pos, Vec2 vel = {}) {
  world::OwnRobot o;
  o.id = id;
  o.pos_m = pos;
  o.vel_mps = vel;
  o.seen = true;
  return o;
}

// The navigator brakes a planned move that runs into a teammate; with the guard's braking made
// negligible the same command keeps its speed, so the brake is the guard's.
TEST(TeammateGuardTest, TheNavigatorBrakesPlannedMovesBeforeATeammate) {
  world::Belief b;
  b.ball.valid = false;
  // Robot 1 at 1.5 m/s straight at robot 2, 4 cm from contact, its goal beyond robot 2.
  b.own.push_back(own_robot(1, {-0.23, 0.0}, {1.5, 0.0}));
  b.own.push_back(own_robot(2, {0.0, 0.0}));
  skills::RobotCommand c;
  c.mode = skills::CommandMode::kNavigate;
  c.target_m = {1.0, 0.0};
  NavigatorConfig config;
  Navigator nav(1, config, sim::wire::RandomStream(7, "test/nav"));
  const NavigationResult r = nav.drive(c, b);
  EXPECT_LT(r.motion.world_vel_mps.x, std::sqrt(2.0 * 1.5 * 0.05));
  config.teammate_guard.accel_share = 1e9;  // no guard to speak of
  Navigator unguarded(1, config, sim::wire::RandomStream(7, "test/nav"));
  EXPECT_GT(unguarded.drive(c, b).motion.world_vel_mps.x, 1.0);
}

}  // namespace
}  // namespace stp::nav

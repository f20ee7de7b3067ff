// Braking before a teammate: the last check of a planned move (paper, section 2.2.3, the
// navigation module's safety). ERRT's path keeps a margin from every robot, but the path is
// geometric: when it bends or is replanned, the robot's momentum carries it along its old line
// for a while, and at 1.5 m/s that line can run into a teammate. In matches, robots crossing
// the field to their kickoff places knocked teammates out of theirs, so that neither was placed
// when the referee looked. Here a commanded world velocity whose line runs into a teammate is
// slowed along that line so that, braking at a share of the robot's acceleration after one
// period, the robot stops at contact; a velocity that passes the teammate or leads away is kept.
//
// Only teammates: touching an opponent is what stealing, marking and a contest for the ball are
// made of, and the planner already keeps a free move clear of them.
#pragma once

#include <span>

#include "sim/wire/vec2.h"

namespace stp::nav {

using sim::wire::Vec2;

struct TeammateGuardConfig {
  // Centre distance at which two robots touch, plus a little: tracking is a few millimetres off.
  double contact_margin_m = 0.01;
  // Braking uses this share of the robot's acceleration; the rest covers the latency between
  // the command and the robot (as the defense-area guard, navigator.h).
  double accel_share = 0.5;
};

// `v_mps` of a robot at `p`, when its line runs into the circle of `contact_radius_m` around
// `centre_m`, slowed along that line so that, braking at `accel_mps2` after one period of
// `dt_s`, it stops at the circle. A velocity whose line passes the circle, or leads away from
// it, is kept: driving past a teammate is not slowed.
Vec2 guard_circle(Vec2 p, Vec2 v_mps, Vec2 centre_m, double contact_radius_m, double accel_mps2,
                  double dt_s);

// guard_circle for every teammate at `teammates_m`, robots of `robot_radius_m`.
Vec2 guard_teammates(Vec2 p, Vec2 v_mps, std::span<const Vec2> teammates_m, double robot_radius_m,
                     double max_accel_mps2, double dt_s, const TeammateGuardConfig& config);

}  // namespace stp::nav

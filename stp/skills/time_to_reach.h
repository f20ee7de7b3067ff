// How long a robot would take to drive to a point (paper, section 4.1: tactics estimate the time
// a robot needs to take them on, the cost role assignment minimises). Skills drive through motion
// control, so the skill layer answers with the motion controller's own prediction; tactics ask
// here instead of reaching past skills into navigation. Team frame, SI units.
#pragma once

#include "sim/wire/vec2.h"
#include "stp/world/belief.h"

namespace stp::skills {

// What time_to_reach gives for a robot that is not in the belief: large and finite.
inline constexpr double kUnreachable_s = 1e6;

// Time for robot `robot_id` to reach `target_m` with the default motion limits (trapezoid.h),
// obstacles ignored; kUnreachable_s when the robot is not in the belief.
double time_to_reach(const world::Belief& belief, int robot_id, sim::wire::Vec2 target_m);

}  // namespace stp::skills

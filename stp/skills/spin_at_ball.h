// SpinAtBall (paper, Table 11): the ball is stuck at the robot, against a wall, in a corner or
// against an opponent (ball_sensors.h's ball_pinned), and pushing does not move it: spin in
// place so that the robot sweeps the ball out sideways. The ball's contacts are frictionless in
// the simulator, as a rolling ball nearly is (sim/ball.h), so the round side of a spinning robot
// slides past the ball; what moves it is the edge of the flat front (15 mm inside the body's
// circle) swept round into it. The robot therefore presses toward the ball at spin_press_mps
// while it spins: the front's edge comes round, the robot closes the gap, and the edge strikes
// the ball tangentially; a ball squeezed between the front and a wall (or an opponent) squirts
// out along it. The direction is fixed when the skill begins: the surface of a robot spinning
// at omega moves at omega x r at the contact point r (from the robot's centre to the ball), so
// the spin sign is that of cross(r, n), n the direction the ball should go (toward the aim
// target, else away from the wall). Dribbler off.
// Transitions: the ball moved spin_moved_m since the start -> GotoBall (BallMoved);
// spin_timeout_s -> GotoBall (Timeout), which first backs off (goto_ball.h).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> spin_at_ball_transition(const SkillContext& ctx);
nav::RobotCommand spin_at_ball_command(const SkillContext& ctx);
// +1 counter-clockwise, -1 clockwise (fixed by the skill's entry).
double spin_direction(const SkillContext& ctx);

}  // namespace stp::skills

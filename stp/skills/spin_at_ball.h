// SpinAtBall (paper, Table 11): stuck beside the ball at a wall (or in a corner), spin in place
// so the robot's side sweeps the ball free. The direction is fixed when the skill begins: the
// surface of a robot spinning at omega moves at omega x r at the contact point r (from the
// robot's centre to the ball), so the spin sign is that of cross(r, n), n the direction the ball
// should go (toward the aim target, else away from the wall). Dribbler off.
// Transitions: the ball moved spin_moved_m since the start -> GotoBall (BallMoved);
// spin_timeout_s -> GotoBall (Timeout).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> spin_at_ball_transition(const SkillContext& ctx);
RobotCommand spin_at_ball_command(const SkillContext& ctx);

}  // namespace stp::skills

// Position (the Position machine; the position and position_for_* tactics of Table 2): go to the
// tactic's target_m around obstacles and hold it, facing theta_rad, or the ball when the tactic
// asks (face_ball). No transitions: the tactic moves it on by changing the machine (Table 11:
// "Position, Command, GotoBall").
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> position_transition(const SkillContext& ctx);
nav::RobotCommand position_command(const SkillContext& ctx);

// The heading a holding skill keeps: toward the ball when asked and known, else theta_rad.
double holding_heading(const SkillContext& ctx);

}  // namespace stp::skills

// Velocity (the Velocity machine; the velocity tactic of Table 2): the tactic's robot-frame
// velocity sent directly (section 4.2: "In some cases, commands are sent directly to the
// robot"). No transitions.
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> velocity_transition(const SkillContext& ctx);
nav::RobotCommand velocity_command(const SkillContext& ctx);

}  // namespace stp::skills

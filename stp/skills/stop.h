// Stop (the Stop machine; the stop tactic of Table 2): zero velocity, dribbler and kicker off.
// No transitions.
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> stop_transition(const SkillContext& ctx);
nav::RobotCommand stop_command(const SkillContext& ctx);

}  // namespace stp::skills

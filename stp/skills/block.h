// Block (the Block and Goalie machines; the defend_*, block, mark and goalie tactics of Table 2):
// hold the point the tactic evaluated (section 4.3's defensive evaluations) facing the ball,
// navigating there from afar and driving straight there (kMove) within block_move_m, where
// every frame counts against a shot, unless another robot stands in the way (it would be
// pushed: a teammate at the ball pressed into the wall).
// Transitions (Goalie): the ball lying still in our defense area while the game runs
// -> GotoBall (BallInDefenseArea), which then clears it (GotoBall, Kick).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> block_transition(const SkillContext& ctx);
nav::RobotCommand block_command(const SkillContext& ctx);

}  // namespace stp::skills

// BumpToGoal (paper, Table 11): lined up behind a ball close to the target (or charging, the
// charge_ball tactic), push it there without stopping to settle it: drive straight through the
// ball along the target line at bump_speed_mps, dribbler off. Entered from GotoBall (CanBump).
// Transitions (MoveBall):
//   the ball on the front, the kicker ready, the shot lined up  -> Kick (CanKick)
//   the target further than bump_exit_m (not when charging)     -> GotoBall (TargetTooFar)
//   the robot off the line behind the ball                      -> GotoBall (BallTooFarToSide)
//   the ball ran away from the front                            -> GotoBall (BallAwayFromMe)
//   the tactic stopped asking for a kick                        -> GotoBall (AimLost)
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> bump_to_goal_transition(const SkillContext& ctx);
nav::RobotCommand bump_to_goal_command(const SkillContext& ctx);

}  // namespace stp::skills

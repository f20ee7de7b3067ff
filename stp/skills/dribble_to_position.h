// DribbleToPosition (the DribbleToPoint machine; the dribble_to_position tactic of Table 2; the
// paper, section 4.2: "push the ball toward the target location with the dribbler bar
// spinning"): the ball on the dribbler, carry it to the tactic's target_m (where the ball should
// end) and turn to its theta_rad there. Far from the target the robot faces the way it carries
// the ball; within dribble_arrive_m it turns, pivoting about the ball, to the final heading.
// The carrying motion is DriveToGoal's (dribbling speed and turn rate, pivot when the heading
// error is large).
// Transitions (DribbleToPoint):
//   the ball off the front or slid to the side -> GotoBall (BallTooFarToSide, BallLost)
//   stuck with the ball at a wall               -> PullOffWall (BallOnWall)
//   short of the target, the ball pinned       -> SpinAtBall (SpinOffWall, BallPinned)
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> dribble_to_position_transition(const SkillContext& ctx);
nav::RobotCommand dribble_to_position_command(const SkillContext& ctx);

}  // namespace stp::skills

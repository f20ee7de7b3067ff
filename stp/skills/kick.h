// Kick (paper, Table 11 and Fig. 8 (e)): the ball on the front and the shot lined up: hold the
// aim, close the last gap to the plate at low speed with the dribbler on (it pulls the ball
// onto the bar, inside the kicker's 6 mm reach) and command the kick; the robot's kicker fires
// when the ball touches the plate (sim/robot.h), at the tactic's speed, at most 4 m/s.
// Transitions:
//   the ball off the front (kicked, or lost)                  -> GotoBall (BallNotOnFront)
//   MoveBall: the aim error beyond aim_exit_factor x tolerance, or the tactic no longer kicks
//                                                              -> DriveToGoal (AimLost)
//   no kick after kick_timeout_s: MoveBall -> DriveToGoal, Goalie -> GotoBall (Timeout)
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> kick_transition(const SkillContext& ctx);
nav::RobotCommand kick_command(const SkillContext& ctx);

}  // namespace stp::skills

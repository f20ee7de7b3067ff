// ReceiveBall (the Receive machine; the receive_pass and receive_deflection tactics of Table 2;
// Fig. 5): meet a pass on its line. While the ball comes toward the robot faster than
// receive_moving_mps, the robot goes to the point of the ball's path nearest to it and turns its
// front to the ball: to settle it (dribbler on), facing the ball; to one-touch it on toward
// deflect_to_m (kicker armed), facing the target (the simulated kicker discards the incoming
// ball's motion) or, by configuration, the bisector of the incoming and outgoing directions
// (one_touch_incoming_weight). Before the pass it waits at the tactic's target_m, facing the ball
// (or the one-touch direction). A settled ball (on the dribbler) is held where it is.
//
//      ball o ------> . meeting point (nearest point of the path)  <- robot's front, facing
//                     |                                               the ball or the target
//                   robot
//
// Transitions (Receive): the ball within receive_near_m of the robot, not on its front and not
// coming at receive_moving_mps (it stopped short, or bounced off) -> GotoBall (BallStopped).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> receive_ball_transition(const SkillContext& ctx);
nav::RobotCommand receive_ball_command(const SkillContext& ctx);

}  // namespace stp::skills

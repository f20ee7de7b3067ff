// GotoBall (paper, section 4.2 and Table 11; Fig. 8 (c)): get the ball onto the robot's front,
// facing where it should go. The robot stages behind the ball on the line from the target
// through the ball (ball_approach.h), going around the ball rather than through it
// (avoid_ball), then, once inside the cone behind the ball and facing along the line, drives
// into it straight (kMove) at reduced speed with the dribbler on, aiming a little further back
// the further it is off the line so that it slides onto the line before it touches the ball.
// In the Receive machine, where GotoBall is the last skill, a ball on the dribbler is held.
// After a spin that did not free the ball (SpinAtBall's Timeout) it first backs off from the
// ball for spin_backoff_s, spin_backoff_m clear of touching (a pinned ball is let go, an
// opponent pressing on it moves it), making no transition but a shot meanwhile.
//
// Back from StealBall or PullOffWall (not by the tactic's command), it does not hand over to
// the same skill again for reentry_hold_s (hysteresis in time against a flickering predicate).
//
// Transitions, by machine (in priority order; Table 11 for MoveBall):
//   MoveBall:       GotAShot -> Kick, BallOnWall -> PullOffWall, WithinDriveRange -> DriveToGoal,
//                   CanSteal -> StealBall, SpinOffWall -> SpinAtBall (stuck beside the
//                   ball at a wall, or the ball pinned there), BallPinned -> SpinAtBall (the
//                   ball pinned between us and an opponent), CanBump -> BumpToGoal
//   DribbleToPoint: BallOnWall -> PullOffWall, GotBall -> DribbleToPosition,
//                   SpinOffWall, BallPinned -> SpinAtBall
//   Receive:        BallComing, BallAwayFromMe -> ReceiveBall
//   Goalie:         GotAShot -> Kick, BallLeftDefenseArea, BallMoving -> Block
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> goto_ball_transition(const SkillContext& ctx);
nav::RobotCommand goto_ball_command(const SkillContext& ctx);

// Keep a ball that is on the dribbler where it is: stand, dribbler on (the end of receiving).
nav::RobotCommand hold_ball_command(const SkillContext& ctx);

}  // namespace stp::skills

// DriveToGoal (paper, Table 4 and Fig. 8 (d)): the ball on the dribbler, push it toward the
// target, turning with it, until the shot is on. Transitions as Table 4, in its order:
//   1. MoveBall AND ball_on_front AND can_kick AND shot_is_good      -> Kick (CanKick)
//   2. the ball not on the front AND visible (Table 4 prints "ball_on_front AND ball_is_visible";
//      read as the ball seen off the front: on the dribbler it is hidden), or slid to the side
//                                                                     -> GotoBall
//                                                                     (BallTooFarToSide)
//      the ball neither seen nor believed held for ball_lost_s       -> GotoBall (BallLost)
//   3. robot_distance_from_wall < spin_wall_m AND the robot stuck     -> SpinAtBall (SpinOffWall)
//   4. the ball pinned for pinned_s (ball_sensors.h): against a wall   -> SpinAtBall (SpinOffWall)
//      between us and an opponent (a scrum)                           -> SpinAtBall (BallPinned)
// After a kick that did not fire (Kick's Timeout) it drives kick_retry_s before trying again.
//
// Command generation (Table 4's calculateTarget): the heading turns toward the target at the
// dribbling turn rate; while the aim error is above pivot_rad the robot pivots about the ball
// (its centre on the circle of touching positions), otherwise it navigates (Table 4:
// command.navigate <- true) toward a point at most drive_carrot_m ahead of the ball, never past
// the target, at the dribbling speed, with the dribbler on.
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> drive_to_goal_transition(const SkillContext& ctx);
nav::RobotCommand drive_to_goal_command(const SkillContext& ctx);

// The shared carrying motion of DriveToGoal and DribbleToPosition: the ball toward `ball_goal_m`
// with the robot turning toward `want_heading_rad`.
nav::RobotCommand carry_ball_command(const SkillContext& ctx, Vec2 ball_goal_m,
                                     double want_heading_rad);
// Whether the ball has slipped off a carrying robot's front (rule 2 above), and why.
std::optional<Cause> ball_slipped(const SkillContext& ctx);

}  // namespace stp::skills

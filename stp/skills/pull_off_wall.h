// PullOffWall (the brief's "pull the ball off a wall by dribbling backwards"; the paper, section
// 4.2: "A different sequence would be required if the ball were against the wall ... such as
// pulling the ball off the wall"): GotoBall took the ball facing the wall because the staging
// point behind it was unreachable (ball_approach.h); now back away from the wall, slowly, with
// the dribbler on and the heading held, until the robot could get behind the ball on the
// target line with pull_clear_margin_m to spare. A ball on the front but not yet within the
// dribbler's grip (a ball that rolled into the corner ahead of the robot) is closed in on first,
// slowly, with the heading held: the bar grips only within 12 mm (sim/robot.h).
// Transitions:
//   the staging point on the target line reachable             -> GotoBall (BallOffWall)
//   the ball seen off the front                                 -> GotoBall (BallNotOnFront)
//   the ball neither seen nor held for ball_lost_s              -> GotoBall (BallLost)
//   the ball pinned (ball_sensors.h) while pulling for pinned_s -> SpinAtBall (SpinOffWall)
//   pull_timeout_s                                              -> GotoBall (Timeout)
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> pull_off_wall_transition(const SkillContext& ctx);
nav::RobotCommand pull_off_wall_command(const SkillContext& ctx);

}  // namespace stp::skills

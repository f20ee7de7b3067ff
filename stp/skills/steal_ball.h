// StealBall (paper, Table 11 and Fig. 8 (a)-(b)): an opponent holds the ball; drive into the
// ball from the side, across the opponent's line to the ball, on the side that sends the ball
// toward our target, with the dribbler on to take it. Going straight at the opponent's front
// only pushes the ball back into it. Within steal_direct_m, unless it would push the ball back
// into the opponent's dribbler or toward our own goal, it drives straight into the ball from where
// it is (an opponent that turns with the ball moves the side staging point away faster than we can
// follow). Where that side's staging point is against a wall (a ball held along a wall or in a
// corner) and the other side's is not, it comes in from the other.
//
//        opp o-->(ball)      we come in along n, perpendicular to opp -> ball, n chosen on the
//                  ^          side of the target; first to the staging point ball - n * stage,
//                  |  n       then straight through the ball.
//                 us
//
// Transitions (MoveBall): BallAwayFromMe -> GotoBall (the ball got away from us),
// BallAwayFromOpp -> GotoBall (the opponent lost it: take it normally), the ball pinned between
// us and the opponent (or a wall) for pinned_s -> SpinAtBall (BallPinned, SpinOffWall: the scrum),
// steal_timeout_s -> GotoBall (Timeout: approach anew).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> steal_ball_transition(const SkillContext& ctx);
nav::RobotCommand steal_ball_command(const SkillContext& ctx);

}  // namespace stp::skills

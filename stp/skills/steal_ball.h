// StealBall (paper, Table 11 and Fig. 8 (a)-(b)): an opponent holds the ball; drive into the
// ball from the side, across the opponent's line to the ball, on the side that sends the ball
// toward our target, with the dribbler on to take it. Going straight at the opponent's front
// only pushes the ball back into it.
//
//        opp o-->(ball)      we come in along n, perpendicular to opp -> ball, n chosen on the
//                  ^          side of the target; first to the staging point ball - n * stage,
//                  |  n       then straight through the ball.
//                 us
//
// Transitions (MoveBall): BallAwayFromMe -> GotoBall (the ball got away from us),
// BallAwayFromOpp -> GotoBall (the opponent lost it: take it normally).
#pragma once

#include <optional>

#include "stp/skills/skill_context.h"

namespace stp::skills {

std::optional<Transition> steal_ball_transition(const SkillContext& ctx);
RobotCommand steal_ball_command(const SkillContext& ctx);

}  // namespace stp::skills

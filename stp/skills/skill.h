// The skills (paper, section 4.2 and Table 11): focused control policies, each a state of one or
// more skill state machines (skill_machine.h). The enum's order is the order of Table 11 (its
// rows are printed in this order, transition_stats.h), then the skills the paper names
// elsewhere (Fig. 8, Table 2) and those this implementation needs for the other machines.
// The names are the paper's CamelCase ("GotoBall").
#pragma once

#include <cstddef>

namespace stp::skills {

enum class Skill {
  kGotoBall,           // get the ball onto the front, from behind it along the line to the target
  kStealBall,          // an opponent has the ball: drive into it from the side
  kDriveToGoal,        // the ball on the dribbler: push it toward the target, turning with it
  kBumpToGoal,         // push the ball at the target without settling it (near the target)
  kKick,               // the ball on the front and aimed: fire the kicker
  kSpinAtBall,         // stuck with the ball at a wall: spin to knock it free
  kPosition,           // go to a pose and hold it
  kPullOffWall,        // the ball against a wall: dribble it backwards off the wall
  kDribbleToPosition,  // the ball on the dribbler: carry it to a pose without kicking
  kReceiveBall,        // meet a moving ball on its line; settle it or one-touch it on
  kBlock,              // hold a point the tactic evaluated (between ball and goal)
  kStop,               // stand still
  kVelocity,           // the requested robot-frame velocity, directly
};

inline constexpr std::size_t kSkillCount = static_cast<std::size_t>(Skill::kVelocity) + 1;

const char* to_string(Skill s);

}  // namespace stp::skills

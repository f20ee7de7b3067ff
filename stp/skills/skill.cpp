// Skill names as printed in the paper's Table 11; see skill.h.
#include "stp/skills/skill.h"

namespace stp::skills {

const char* to_string(Skill s) {
  switch (s) {
    case Skill::kGotoBall:
      return "GotoBall";
    case Skill::kStealBall:
      return "StealBall";
    case Skill::kDriveToGoal:
      return "DriveToGoal";
    case Skill::kBumpToGoal:
      return "BumpToGoal";
    case Skill::kKick:
      return "Kick";
    case Skill::kSpinAtBall:
      return "SpinAtBall";
    case Skill::kPosition:
      return "Position";
    case Skill::kPullOffWall:
      return "PullOffWall";
    case Skill::kDribbleToPosition:
      return "DribbleToPosition";
    case Skill::kReceiveBall:
      return "ReceiveBall";
    case Skill::kBlock:
      return "Block";
    case Skill::kStop:
      return "Stop";
    case Skill::kVelocity:
      return "Velocity";
  }
  return "Stop";
}

}  // namespace stp::skills

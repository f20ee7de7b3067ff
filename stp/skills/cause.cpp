// Cause names as printed in the paper's Table 11; see cause.h.
#include "stp/skills/cause.h"

namespace stp::skills {

const char* to_string(Cause c) {
  switch (c) {
    case Cause::kCommand:
      return "Command";
    case Cause::kGotAShot:
      return "GotAShot";
    case Cause::kWithinDriveRange:
      return "WithinDriveRange";
    case Cause::kCanSteal:
      return "CanSteal";
    case Cause::kSpinOffWall:
      return "SpinOffWall";
    case Cause::kCanBump:
      return "CanBump";
    case Cause::kBallAwayFromMe:
      return "BallAwayFromMe";
    case Cause::kBallAwayFromOpp:
      return "BallAwayFromOpp";
    case Cause::kCanKick:
      return "CanKick";
    case Cause::kBallTooFarToSide:
      return "BallTooFarToSide";
    case Cause::kTargetTooFar:
      return "TargetTooFar";
    case Cause::kBallNotOnFront:
      return "BallNotOnFront";
    case Cause::kBallMoved:
      return "BallMoved";
    case Cause::kBallOnWall:
      return "BallOnWall";
    case Cause::kBallOffWall:
      return "BallOffWall";
    case Cause::kBallLost:
      return "BallLost";
    case Cause::kAimLost:
      return "AimLost";
    case Cause::kTimeout:
      return "Timeout";
    case Cause::kGotBall:
      return "GotBall";
    case Cause::kBallComing:
      return "BallComing";
    case Cause::kBallStopped:
      return "BallStopped";
    case Cause::kBallAtOurGoal:
      return "BallAtOurGoal";
    case Cause::kBallInDefenseArea:
      return "BallInDefenseArea";
    case Cause::kBallLeftDefenseArea:
      return "BallLeftDefenseArea";
    case Cause::kBallMoving:
      return "BallMoving";
    case Cause::kBallPinned:
      return "BallPinned";
  }
  return "Command";
}

}  // namespace stp::skills

// Why a skill transition happened (paper, section 6.2 and Table 11's "Cause" column). The first
// thirteen are the paper's own causes, in the order Table 11 lists them; the rest name the
// transitions of the skills and machines the paper does not show (Fig. 8, Table 2).
// kCommand is the transition the tactic makes by changing (or restarting) the skill state
// machine: "If the skill state machine differs from that executed previously, then execution
// begins at the first skill in the state machine" (section 3.2, Table 1).
#pragma once

#include <cstddef>

namespace stp::skills {

enum class Cause {
  // Table 11.
  kCommand,           // the tactic changed or restarted the machine
  kGotAShot,          // GotoBall: the ball on the front, the kicker ready, the shot lined up
  kWithinDriveRange,  // GotoBall: the ball on the front, close enough to centre to drive it
  kCanSteal,          // GotoBall: an opponent holds the ball and we are close
  kSpinOffWall,       // stuck beside the ball at a wall
  kCanBump,           // GotoBall: lined up behind a ball near the target
  kBallAwayFromMe,    // the ball is too far away for the skill
  kBallAwayFromOpp,   // StealBall: the opponent no longer holds the ball
  kCanKick,           // DriveToGoal, BumpToGoal: the shot is lined up
  kBallTooFarToSide,  // the ball slid off the front (or the robot is no longer behind it)
  kTargetTooFar,      // BumpToGoal: the target is too far to bump the ball there
  kBallNotOnFront,    // Kick, PullOffWall: the ball left the front (kicked, or lost)
  kBallMoved,         // SpinAtBall: the spin freed the ball
  // Transitions of this implementation.
  kBallOnWall,           // GotoBall, DribbleToPosition: the ball cannot be got behind at a wall
  kBallOffWall,          // PullOffWall: the ball is far enough off the wall to get behind it
  kBallLost,             // unseen and not believed on the dribbler for too long
  kAimLost,              // Kick: the aim drifted outside the tolerance, or kicking was disabled
  kTimeout,              // the skill ran longer than it may
  kGotBall,              // GotoBall (DribbleToPoint): the ball on the front, ready to carry
  kBallComing,           // GotoBall (Receive): the ball moves toward the robot
  kBallStopped,          // ReceiveBall: the ball stopped short of the robot
  kBallInDefenseArea,    // Block (Goalie): the ball lies still in our defense area: clear it
  kBallLeftDefenseArea,  // GotoBall (Goalie): the ball is out of our defense area
  kBallMoving,           // GotoBall (Goalie): the ball moves fast: block instead
  kBallAtOurGoal,        // GotoBall (Goalie): the only approach pushes the ball at our goal
  kBallPinned,  // DriveToGoal, StealBall, GotoBall: the ball still between us and an opponent
};

inline constexpr std::size_t kCauseCount = static_cast<std::size_t>(Cause::kBallPinned) + 1;

const char* to_string(Cause c);

}  // namespace stp::skills

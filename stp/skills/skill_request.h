// The interface between a tactic and the skill layer (paper, section 3.2 and Table 1): the
// tactic names a skill state machine (SSM) and sets the parameters (SParams) the executing
// skill reads. "If the skill state machine differs from that executed previously, then execution
// begins at the first skill in the state machine ... If the skill state machine did not change,
// then execution continues at the last skill transitioned to." The tactic refreshes the
// parameters every frame (section 7: "the active tactic continually updates the parameters used
// by the active skill").
#pragma once

#include <optional>

#include "sim/wire/vec2.h"
#include "stp/nav/robot_command.h"

namespace stp::skills {

using sim::wire::Vec2;

// The skill state machines. The first skill of each is in skill_machine.cpp.
enum class Machine {
  kStop,            // Stop: stand still
  kVelocity,        // Velocity: the requested velocity, directly
  kPosition,        // Position: go to a pose and hold it
  kMoveBall,        // Table 3 and Fig. 8: GotoBall, StealBall, DriveToGoal, BumpToGoal, Kick,
                    // SpinAtBall, PullOffWall; the ball to `target_m` by kick or dribble
  kDribbleToPoint,  // GotoBall, DribbleToPosition: carry the ball to a pose without kicking
  kReceive,         // ReceiveBall: meet a pass on its line, then one-touch or settle
  kGoalie,          // Block (and clear when the ball stops in the defense area)
  kBlock,           // Block: stay between the ball and a guarded point/line (defenders)
};

const char* to_string(Machine m);

// How the ball should leave the robot in MoveBall.
enum class KickMode {
  kNoKick,        // dribble toward target_m (Table 3, line 17)
  kKickIfWeCan,   // kick at target_m when the shot is lined up (Table 3, lines 5 and 13)
  kKickAnywhere,  // clear: kick as soon as the ball is on the front and roughly toward target
};

const char* to_string(KickMode k);

// The tactic the skill runs for, which transitions may condition on (Table 4, "conditioning on
// the active tactic"). Only the distinctions skills actually make are named.
enum class TacticKind { kOther, kShoot, kPass, kClear, kSteal, kDribble, kSpin, kCharge, kGoalie };

const char* to_string(TacticKind t);

struct SkillParams {
  TacticKind tactic = TacticKind::kOther;
  // MoveBall: where the ball should go (aim point); DribbleToPoint and Position: where the robot
  // (Position) or the ball (DribbleToPoint) should end; Receive: where to meet the ball if it is
  // not yet moving; Block: the point to hold (from the evaluation module).
  Vec2 target_m;
  double theta_rad = 0.0;  // Position, DribbleToPoint: final heading
  bool face_ball = false;  // Position, Block: face the ball instead of theta_rad
  KickMode kick = KickMode::kNoKick;
  double kick_speed_mps = 4.0;
  // Half-width of the open interval around target_m (radians seen from the ball): Kick fires
  // when the robot's aim error is inside it (a shot at a wide open goal may be less precise).
  double aim_tolerance_rad = 0.05;
  // Goalie: where a clearing kick should go (the tactic's aim evaluation); nullopt: straight
  // away from our goal.
  std::optional<Vec2> clear_to_m;
  // Receive: where the pass goes next (one-touch deflection at the goal), if anywhere.
  std::optional<Vec2> deflect_to_m;
  // Velocity machine: robot-frame velocity.
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double omega_radps = 0.0;
  // Navigation (copied into the nav::RobotCommand the skills produce).
  bool avoid_ball = false;
  double ball_keep_out_m = 0.0;
  bool avoid_our_defense_area = true;
  bool avoid_their_defense_area = true;
  double max_speed_mps = 0.0;  // 0: the robot's limit
  bool operator==(const SkillParams&) const = default;
};

struct SkillRequest {
  Machine machine = Machine::kStop;
  SkillParams params;
  bool operator==(const SkillRequest&) const = default;
};

}  // namespace stp::skills

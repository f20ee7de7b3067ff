// What a skill asks of the layers below it for one frame (paper, section 2.2.3 and Table 1):
// "Each skill can command the robot to perform actions either directly, through motion control,
// or through navigation." The mode says which; the navigator (stp/nav/navigator.h) turns the
// command into a radio packet: ERRT for kNavigate, trapezoidal motion control toward the target
// for kNavigate and kMove, the velocity as it is for kVelocity, zero for kStop. Team frame,
// SI units. The hand-off from skills to navigation, so it belongs to the layer that reads it:
// navigation sits below skills and knows nothing of them.
#pragma once

#include "sim/wire/vec2.h"

namespace stp::nav {

using sim::wire::Vec2;

enum class CommandMode {
  kStop,      // zero velocity
  kNavigate,  // plan around obstacles to target_m, then motion control
  kMove,      // motion control straight to target_m (final approaches, the ball on the dribbler)
  kVelocity,  // robot-frame velocity sent directly
};

const char* to_string(CommandMode m);

struct RobotCommand {
  CommandMode mode = CommandMode::kStop;
  Vec2 target_m;           // kNavigate, kMove
  double theta_rad = 0.0;  // heading to hold at and on the way to the target
  // kVelocity: robot frame, forward / left / counter-clockwise.
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double omega_radps = 0.0;
  // Speed cap for this command (0: the robot's own limit), e.g. while dribbling.
  double max_speed_mps = 0.0;
  // Turn-rate cap for this command (0: the robot's own limit): a ball on the dribbler is lost
  // when the robot turns hard (the dribbler's grip is bounded, sim/robot.h).
  double max_omega_radps = 0.0;
  double kick_speed_mps = 0.0;  // 0: no kick; the robot kicks when the ball is on the plate
  bool dribble = false;
  // Navigation obstacles beyond the other robots (which are always obstacles).
  bool avoid_ball = false;               // circle the ball instead of touching it
  double ball_margin_m = 0.0;            // extra clearance from the ball when avoid_ball
  bool avoid_our_defense_area = true;    // false for the goalie
  bool avoid_their_defense_area = true;  // SSL 2004: attackers stay out of it
  // Keep out of the circle of this radius around the ball (stop and restarts: 0.5 m).
  double ball_keep_out_m = 0.0;
  // kNavigate, kMove: keep driving to the target held so far while the new one is within this
  // of it (0: follow every target). A robot taking its place for a restart must be still when
  // the referee judges it, and the bang-bang control turns a 1 cm twitch of a target (belief
  // noise, a teammate moving) into 0.24 m/s, more than the referee's 0.1 m/s "placed".
  double hold_target_m = 0.0;
  bool operator==(const RobotCommand&) const = default;
};

}  // namespace stp::nav

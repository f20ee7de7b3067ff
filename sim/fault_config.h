// Faults injected into a match (the "faults" key of the match config; docs/scenario-format.md):
// what a real Small-Size match threw at a team, each switched on by the config and off by
// default, so a match with no fault is exactly the match without this file.
//
// - camera blackouts: a team's camera delivers nothing from start_s to end_s;
// - frame-drop bursts: from start_s to end_s each of a team's frames is lost with drop_rate
//   (on top of camera.drop_rate);
// - radio loss bursts: a two-state Gilbert-Elliott channel (Gilbert 1960, Elliott 1963) on a
//   team's radio from start_s to end_s, a good and a bad state with their own loss rates and
//   mean sojourn times, stepped once per physics tick;
// - robot faults from t_s on: "dead" (ignores every packet, its motors stop), "spin" (ignores
//   its packets and turns in place at spin_radps) or "drift" (follows its packets with a
//   constant velocity error drift_mps in its own frame, as a worn wheel gives);
// - camera bumps: at t_s a team's camera is knocked to a new pose (position and tilts change by
//   the given amounts), while the team still holds its old calibration;
// - referee link faults from start_s to end_s: each RefBox character issued is lost with
//   loss_rate, else sent twice with repeat_rate, and delayed by delay_s on top of
//   referee.latency_s (the link keeps its order: a character never overtakes an earlier one).
//
// Randomness (DESIGN.md section 4): each fault that draws has its own stream of the match seed,
// "faults/<kind>/<index>" by its position in its list, so adding or removing one fault never
// shifts another's draws, nor any stream of a match without faults.
#pragma once

#include <vector>

#include "sim/wire/team_colour.h"
#include "sim/wire/vec2.h"

namespace sim {

struct CameraBlackout {
  wire::TeamColour team = wire::TeamColour::kYellow;
  double start_s = 0.0;
  double end_s = 0.0;
  bool operator==(const CameraBlackout&) const = default;
};

struct FrameDropBurst {
  wire::TeamColour team = wire::TeamColour::kYellow;
  double start_s = 0.0;
  double end_s = 0.0;
  double drop_rate = 0.5;  // fraction of the window's frames lost
  bool operator==(const FrameDropBurst&) const = default;
};

struct RadioBurst {
  wire::TeamColour team = wire::TeamColour::kYellow;
  double start_s = 0.0;
  double end_s = 0.0;
  double good_loss_rate = 0.0;  // packets lost in the good state
  double bad_loss_rate = 0.9;   // and in the bad state
  double mean_good_s = 1.0;     // mean time in the good state before a burst
  double mean_bad_s = 0.2;      // mean length of a burst
  bool operator==(const RadioBurst&) const = default;
};

enum class RobotFaultKind { kDead, kSpin, kDrift };

struct RobotFault {
  wire::TeamColour team = wire::TeamColour::kYellow;
  int id = 0;
  double t_s = 0.0;
  RobotFaultKind kind = RobotFaultKind::kDead;
  double spin_radps = 4.0;         // kSpin: the turn rate it is stuck at
  wire::Vec2 drift_mps{0.2, 0.0};  // kDrift: velocity error, robot frame
  bool operator==(const RobotFault&) const = default;
};

struct CameraBump {
  wire::TeamColour team = wire::TeamColour::kYellow;
  double t_s = 0.0;
  double dx_m = 0.0, dy_m = 0.0, dz_m = 0.0;           // the camera's position moves by these
  double drx_rad = 0.0, dry_rad = 0.0, drz_rad = 0.0;  // and its tilts by these
  bool operator==(const CameraBump&) const = default;
};

struct RefereeLinkFault {
  double start_s = 0.0;
  double end_s = 0.0;
  double delay_s = 0.0;      // added to referee.latency_s
  double loss_rate = 0.0;    // characters lost
  double repeat_rate = 0.0;  // characters sent twice (of those not lost)
  bool operator==(const RefereeLinkFault&) const = default;
};

struct FaultConfig {
  std::vector<CameraBlackout> camera_blackouts;
  std::vector<FrameDropBurst> frame_drops;
  std::vector<RadioBurst> radio_bursts;
  std::vector<RobotFault> robots;
  std::vector<CameraBump> camera_bumps;
  std::vector<RefereeLinkFault> referee;
  bool operator==(const FaultConfig&) const = default;

  bool empty() const {
    return camera_blackouts.empty() && frame_drops.empty() && radio_bursts.empty() &&
           robots.empty() && camera_bumps.empty() && referee.empty();
  }
};

}  // namespace sim

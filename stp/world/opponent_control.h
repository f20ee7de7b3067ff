// Whether an opponent has taken the ball (paper, section 5.3: a play's active tactic fails when
// its goal can no longer be reached; section 2.2.2, possession), the world model's second
// judgement of possession: stricter and slower than the possession of possession.h, which flips
// within a tenth of a second for the play predicates. A tactic that gives up on it must not give up
// on a touch, a bounce off an opponent or a scrum, so a frame counts only when one opponent clearly
// has the ball:
//   - tracking believes the unseen ball sits on an opponent's dribbler (on one of ours: never,
//     whatever opponent stands near the estimate); or
//   - on its front: the ball within contact_m of the opponent's centre and moving with it
//     (relative speed under with_mps); or
//   - driven: the ball within drive_m, moving with the opponent, the opponent moving faster
//     than drive_speed_mps with the ball ahead of its motion within facing_rad (opponents have
//     no heading in the belief, DESIGN.md's 2004 patterns; a robot that drives with the ball
//     ahead of it faces it);
// and in every case no robot of ours within lead_m of the opponent's distance to the ball (a
// contested ball is nobody's), with the game running (at a stoppage opponents stand at the ball
// by right).
// Hysteresis in time: such frames for gain_s in a row make the ball held; once held it stays
// held until release_s pass without such a frame (a dribbled ball bobbles), and a new hold after
// that has a new `since`.
// The tracker is a value its user updates once per frame with the belief (an active tactic
// runs one from its first frame, possession_loss.h): the belief stays what crossed the wire.
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "stp/world/belief.h"

namespace stp::world {

struct OpponentControl {
  bool held = false;
  std::optional<int> track;              // the opponent holding it, while held
  std::optional<sim::wire::Time> since;  // when this hold began (its first raw frame)
  bool operator==(const OpponentControl&) const = default;
};

struct OpponentControlConfig {
  // An opponent's front touches the ball at about 0.0965 m from its centre (0.075 m front and
  // 0.0215 m ball) and its round side at 0.1115 m; 0.13 m leaves 2 cm for tracking noise.
  double contact_m = 0.13;
  // A dribbled ball runs a few centimetres ahead of the front while the robot drives.
  double drive_m = 0.2;
  // The ball moves with the robot (a kicked or passing ball is far faster; tracking noise on a
  // held ball is about 0.2 m/s).
  double with_mps = 0.6;
  double drive_speed_mps = 0.3;  // an opponent slower than this is not driving anything
  double facing_rad = 0.8;       // about 45 degrees either side of its motion
  // Our closest robot must be this much farther from the ball than the opponent: about a ball
  // diameter and a half, so a ball between two fronts stays contested.
  double lead_m = 0.06;
  // Half a second in a row (15 frames at 30 Hz): longer than a bounce or a tackle's touch
  // (0.1-0.3 s), well short of an opponent dribbling away (which takes a second to matter).
  double gain_s = 0.5;
  // A held, dribbled ball leaves the front for a frame or two; a tenth of a second more.
  double release_s = 0.2;
  bool operator==(const OpponentControlConfig&) const = default;
};

class OpponentControlTracker {
 public:
  explicit OpponentControlTracker(const OpponentControlConfig& config = {}) : config_(config) {}

  // Once per frame, with the frame's belief (proximity filled in).
  const OpponentControl& update(const Belief& belief);
  const OpponentControl& state() const { return state_; }

  // This frame alone: the opponent track that clearly has the ball, if any.
  std::optional<int> raw(const Belief& belief) const;
  // The first frame of the run of raw frames going on (held or not yet), if one is.
  std::optional<sim::wire::Time> run_since() const { return run_since_; }

 private:
  OpponentControlConfig config_;
  OpponentControl state_;
  std::optional<sim::wire::Time> run_since_;  // first frame of the current run of raw frames
  std::optional<int> run_track_;
  std::optional<sim::wire::Time> last_raw_;  // last raw frame (for the release)
};

}  // namespace stp::world

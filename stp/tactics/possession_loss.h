// The failure of an active tactic whose goal needs our ball (paper, section 5.3: the play
// executor steps on when the active tactic succeeds and ends the play when it fails; Table 2's
// shoot, pass, the dribbling tactics and the receivers): the opponent has taken the ball. The
// world model's rule judges that, with its own hysteresis (stp/world/opponent_control.h: held or
// driven by one opponent, uncontested, for half a second), so a touch or a scrum is no failure;
// each such tactic runs the tracker from its first frame. Only a hold that began after the
// tactic first ran counts: a tactic started while an opponent
// already has the ball (a play chosen on a stale offense) gets its chance to take it back (the
// MoveBall machine steals, Table 11's CanSteal), and a play is not ended, reselected and ended
// again frame after frame. The tactics that exist to contest the ball (steal, active_def,
// charge_ball, clear) do not use it.
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "stp/tactics/tactic.h"
#include "stp/world/belief.h"
#include "stp/world/opponent_control.h"

namespace stp::tactics {

class PossessionLoss {
 public:
  explicit PossessionLoss(const world::OpponentControlConfig& config = {}) : control_(config) {}
  // Call once per frame from run(); true from the frame the opponent's new hold is seen (and
  // from then on: a tactic that failed stays failed until the play moves on).
  bool update(const world::Belief& belief);
  bool lost() const { return lost_; }
  const world::OpponentControl& control() const { return control_.state(); }

 private:
  world::OpponentControlTracker control_;
  bool started_ = false;
  std::optional<sim::wire::Time> hold_at_start_;  // the run in progress when the tactic started
  bool lost_ = false;
};

// The shared last step of those tactics' run(): `out` failed (note "ball lost") once `loss`
// sees the opponent's new hold; success in the same frame wins (the ball left us first).
void fail_on_loss(PossessionLoss& loss, const world::Belief& belief, TacticOutput& out);

}  // namespace stp::tactics

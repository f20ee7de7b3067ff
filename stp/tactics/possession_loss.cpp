// An active tactic's failure when the opponent takes the ball; see possession_loss.h.
#include "stp/tactics/possession_loss.h"

namespace stp::tactics {

bool PossessionLoss::update(const world::Belief& belief) {
  const world::OpponentControl& c = control_.update(belief);
  if (!started_) {
    started_ = true;
    hold_at_start_ = control_.run_since();
  }
  if (lost_) return true;
  if (c.held && c.since != hold_at_start_) lost_ = true;
  return lost_;
}

void fail_on_loss(PossessionLoss& loss, const world::Belief& belief, TacticOutput& out) {
  if (!loss.update(belief) || out.status == TacticStatus::kSucceeded) return;
  out.status = TacticStatus::kFailed;
  out.debug.note = "ball lost";
}

}  // namespace stp::tactics

// The `position_for_rebound <region>` tactic (paper, Table 2, non-active): wait where a shot on
// their goal would come back off the goalie or a post, ready to shoot again. The sample-based
// target evaluation of section 4.3 with this objective for a point p:
//   open(p) * exp(-|p - r|^2 / (2 sigma^2)) * clear(p)
// - open: the open fraction of their goal mouth seen from p (eval::aim), a rebound is only
//   worth having where it can be shot;
// - r: the rebound spot, on the ball's shot line (ball to their goal's centre)
//   `rebound_distance_m` out from the goal (a ball stopped by the goalie comes back along its
//   line, slowed), or the ball itself when it is nearer the goal than that;
// - clear: 0 where the robot would stand in the shot's own path (the ball's radius plus its
//   radius from the segment ball-goal), 1 elsewhere: it must not block the shot it waits on.
// Previous target kept within alpha deviations (RegionSampler, position.h); placement rules
// kept; faces the ball; goes around it.
//
//     their goal ]   r  .  .  . o ball
//                ]  p              (p beside the shot line near r, open to the goal)
#pragma once

#include <string_view>

#include "stp/eval/sample_target.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct PositionForReboundConfig {
  eval::SampleConfig sampling;
  double rebound_distance_m = 0.6;  // from the goal's centre along the shot line
  double rebound_sigma_m = 0.4;     // spread of rebounds around it
  PlacementRules rules;
};

class PositionForRebound : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForRebound(Region region, PositionForReboundConfig config = {});
  std::string_view name() const override { return "position_for_rebound"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Region region_;
  PositionForReboundConfig config_;
  RegionSampler sampler_;
};

}  // namespace stp::tactics

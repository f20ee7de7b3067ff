// The `position_for_loose_ball <region>` tactic (paper, Table 2, non-active; section 4.3:
// "the best position to acquire a loose ball"): be where a ball nobody controls can be picked
// up first. The sample-based target evaluation of section 4.3 with this objective for a point
// p, in metres:
//   -|p - ball_ahead| + opponent_weight * min(nearest opponent's distance from p, opponent_cap_m)
// - ball_ahead: where the ball will be `lookahead_s` from now, rolling on at the carpet's
//   rolling deceleration (DESIGN.md section 7) and stopping if it stops first;
// - the opponent term: open from opponents, a point an opponent stands on is worth less, up to
//   opponent_cap_m away (beyond that an opponent does not contest it).
// Previous target kept within alpha deviations (RegionSampler, position.h); placement rules
// kept; faces the ball. It does not go around the ball: reaching it is the point.
#pragma once

#include <string_view>

#include "stp/eval/sample_target.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct PositionForLooseBallConfig {
  eval::SampleConfig sampling;
  double lookahead_s = 0.5;       // about the time to get there
  double ball_decel_mps2 = 0.35;  // rolling (DESIGN.md section 7)
  double opponent_weight = 0.5;
  double opponent_cap_m = 0.5;
  PlacementRules rules;
};

class PositionForLooseBall : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForLooseBall(Region region, PositionForLooseBallConfig config = {});
  std::string_view name() const override { return "position_for_loose_ball"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

  // Where the ball will be after `t_s` of constant deceleration (exposed for tests).
  static Vec2 ball_ahead(Vec2 pos_m, Vec2 vel_mps, double t_s, double decel_mps2);

 private:
  Region region_;
  PositionForLooseBallConfig config_;
  RegionSampler sampler_;
};

}  // namespace stp::tactics

// The `position_for_pass <region>` tactic (paper, Table 2, non-active; Tables 7 and 8:
// `position_for_pass { R { 1000 0 } { 700 0 } 500 }`): get open for a pass to shoot from, by
// the sample-based target evaluation of section 4.3 ("to receive a pass for a shot on goal the
// robot needs to get into a position that gives it a clear shot on goal ... and a clear shot
// to its teammate with ball possession"). Points are drawn from the region with the team's
// decision stream and valued by eval::receive_pass_value: the open fraction of their goal from
// the point times the open fraction of the pass lane from the ball, minus a penalty per metre
// of pass. The previous target is kept while it is within alpha standard deviations of the best
// sample (RegionSampler, position.h), so that the passer gets a steady target. Faces the ball,
// keeps the placement rules, goes around the ball.
#pragma once

#include <string_view>

#include "stp/eval/sample_target.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct PositionForPassConfig {
  eval::SampleConfig sampling;
  // Half-width of the segment across the pass the ball must reach: a robot radius, the part
  // of the receiver's front a pass can arrive on.
  double reception_half_width_m = 0.09;
  // Per metre of pass: a 2 m pass must find a tenth more open goal than a 1 m one.
  double penalty_per_m = 0.1;
  PlacementRules rules;
};

class PositionForPass : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForPass(Region region, PositionForPassConfig config = {});
  std::string_view name() const override { return "position_for_pass"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Region region_;
  PositionForPassConfig config_;
  RegionSampler sampler_;
};

}  // namespace stp::tactics

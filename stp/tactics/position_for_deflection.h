// The `position_for_deflection <region>` tactic (paper, Table 2, non-active; section 4.3 and
// Fig. 5: "robot 5 begins moving to a good deflection point"): get where a pass can be
// deflected into their goal with one touch. The sample-based target evaluation of section
// 4.3, valued as position_for_pass (open goal from the point times open lane from the ball,
// minus a length penalty) with the open part scaled by how little the ball has to turn:
// cos(turn / 2), the turn being the angle between the pass's direction (ball to point) and
// the shot's (point to the open goal point eval::aim picks), 1 straight through, 0.71 at a
// right angle, 0 straight back. The robot faces the bisector of the ball and that goal point,
// the heading that reflects one into the other. Previous target kept within alpha deviations
// (RegionSampler, position.h); placement rules kept; goes around the ball.
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/eval/sample_target.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct PositionForDeflectionConfig {
  eval::SampleConfig sampling;
  double reception_half_width_m = 0.09;  // as position_for_pass
  double penalty_per_m = 0.1;
  eval::AimConfig aim;
  PlacementRules rules;
};

class PositionForDeflection : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit PositionForDeflection(Region region, PositionForDeflectionConfig config = {});
  std::string_view name() const override { return "position_for_deflection"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

  // The deflection factor cos(turn / 2) for a ball from `ball` redirected at `point` toward
  // `goal_point` (exposed for tests).
  static double turn_factor(Vec2 ball, Vec2 point, Vec2 goal_point);

 private:
  Region region_;
  PositionForDeflectionConfig config_;
  RegionSampler sampler_;
};

}  // namespace stp::tactics

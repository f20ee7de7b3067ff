// The `dribble_to_region <region>` tactic (paper, Table 2, active): carry the ball, without
// kicking, into the region: the DribbleToPoint machine with TacticKind::kDribble to the region's
// centre (made legal for the ball: off the walls, out of the defense areas), arriving turned
// toward their goal. Succeeded when the robot has the ball (ball_handling.h) and the ball is in
// the region. Waits off the ball during stoppages.
#pragma once

#include <string_view>

#include "stp/eval/dribble_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DribbleToRegionConfig {
  BallHandlingConfig handling;
  eval::DribbleTargetConfig legal;  // its wall and defense margins make the centre legal
  bool operator==(const DribbleToRegionConfig&) const = default;
};

class DribbleToRegion : public Tactic {
 public:
  explicit DribbleToRegion(Region region, DribbleToRegionConfig config = {});
  std::string_view name() const override { return "dribble_to_region"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 target(const world::Belief& belief) const;

  Region region_;
  DribbleToRegionConfig config_;
};

}  // namespace stp::tactics

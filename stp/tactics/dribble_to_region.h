// The `dribble_to_region <region>` tactic (paper, Table 2, active): carry the ball, without
// kicking, into the region, to the point of it that is best to have the ball at. The point is
// chosen by the sample-based target evaluation (section 4.3, eval::sample_target: points drawn
// from the region, the previous point kept while it is alpha-near-optimal) with the objective
// dribble_region_value: where the ball is safe and useful once there, and reached without
// running into anyone:
//
//   value(p) = open_weight * open(p)                       the widest open angle at their goal
//            + space_weight * min(1, clear(p) / space_m)   room around p (nearest opponent)
//            - lane_weight * sum of opponents near the carry from the ball to p
//            - distance_weight_per_m * |p - ball|          dribbling is slow and risky
//
// with points first made legal for the ball (eval::legal_dribble_point: off the walls, out of
// the defense areas). The DribbleToPoint machine with TacticKind::kDribble carries the ball
// there, arriving turned toward their goal. Succeeded when the robot has the ball
// (ball_handling.h) and the ball is in the region or within arrived_m of the point (a point made
// legal may lie just outside the region). Waits off the ball during stoppages.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/dribble_target.h"
#include "stp/eval/sample_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DribbleToRegionConfig {
  // An open shot is worth having the ball where it is: one radian of open goal (a wide open
  // goal from close in) counts as much as a free space of space_m.
  double open_weight = 1.0;
  double space_weight = 0.5;
  double space_m = 0.6;  // an opponent farther than this from p leaves it free
  // An opponent within lane_m of the carry's line takes the ball on the way (a robot's
  // diameter and a half); the cost falls linearly to nothing at lane_m.
  double lane_m = 0.3;
  double lane_weight = 0.4;
  double distance_weight_per_m = 0.1;  // as eval::dribble_target: a metre is worth 6 degrees
  double arrived_m = 0.1;              // ball to the chosen point: there
  eval::SampleConfig sampling;
  BallHandlingConfig handling;
  eval::DribbleTargetConfig legal;  // its wall and defense margins make points legal
  bool operator==(const DribbleToRegionConfig&) const = default;
};

// The objective at `p` (as it is; legal_dribble_point first if it matters) for robot
// `robot_id` carrying the ball (its own disc and the ball are no obstacles).
double dribble_region_value(Vec2 p, const world::Belief& belief, int robot_id,
                            const DribbleToRegionConfig& config);

// The region's point for this frame: the sampled best legal point, or `previous` when it is
// alpha-near-optimal; the region's centre (made legal) when there is nothing to sample.
Vec2 dribble_region_target(const world::Belief& belief, int robot_id, const eval::Region& region,
                           Vec2 centre, const DribbleToRegionConfig& config,
                           sim::wire::RandomStream& rng, std::optional<Vec2> previous);

class DribbleToRegion : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit DribbleToRegion(Region region, DribbleToRegionConfig config = {});
  std::string_view name() const override { return "dribble_to_region"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);

  Region region_;
  DribbleToRegionConfig config_;
  std::optional<Vec2> last_target_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics

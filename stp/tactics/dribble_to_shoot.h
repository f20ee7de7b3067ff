// The `dribble_to_shoot <region>` tactic (paper, Table 2, active; Table 7: dribble the ball out
// of their corner, then `shoot A`): carry the ball, without kicking, to the point of the region
// with the best shot. The point is eval::dribble_target restricted to the region (section 4.3:
// sampled from the region, valued by the open goal angle less distance and opponent proximity,
// the previous point kept while alpha-near-optimal); the DribbleToPoint machine with
// TacticKind::kDribble carries the ball there and turns it to the open part of the goal
// (eval::aim from the point). Succeeded when the robot has the ball (ball_handling.h) and the
// ball is in the region or at the point (a point made legal may lie just outside the region),
// which steps the play to its shot. Waits off the ball during stoppages.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/eval/dribble_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DribbleToShootConfig {
  double arrived_m = 0.1;  // ball to the chosen point: there
  BallHandlingConfig handling;
  eval::DribbleTargetConfig dribble;
  eval::AimConfig aim;
  bool operator==(const DribbleToShootConfig&) const = default;
};

class DribbleToShoot : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit DribbleToShoot(Region region, DribbleToShootConfig config = {});
  std::string_view name() const override { return "dribble_to_shoot"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  Region region_;
  DribbleToShootConfig config_;
  std::optional<Vec2> last_target_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics

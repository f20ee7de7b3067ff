// The `dribble_to_position <coordinate> <theta>` tactic (paper, Table 2, active): carry the ball
// to a point and arrive with the given heading, without kicking: the DribbleToPoint machine with
// TacticKind::kDribble, the ball's end point the coordinate (made legal for the ball: off the
// walls, out of the defense areas). Succeeded when the robot has the ball (ball_handling.h), the
// ball is within arrived_m of the point and the robot's heading within heading_tolerance_rad of
// theta. Waits off the ball during stoppages.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <string_view>

#include "stp/eval/dribble_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DribbleToPositionConfig {
  double arrived_m = 0.08;
  double heading_tolerance_rad = 0.15;
  BallHandlingConfig handling;
  eval::DribbleTargetConfig legal;  // its wall and defense margins make the point legal
  bool operator==(const DribbleToPositionConfig&) const = default;
};

class DribbleToPosition : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  DribbleToPosition(Coordinate c, double theta_rad, DribbleToPositionConfig config = {});
  std::string_view name() const override { return "dribble_to_position"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  Vec2 target(const world::Belief& belief) const;

  Coordinate c_;
  double theta_rad_;
  DribbleToPositionConfig config_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics

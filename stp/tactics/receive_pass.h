// The `receive_pass` tactic (paper, Table 2, active; Table 8: `position_for_pass`, then
// `receive_pass`, then `shoot A`): wait for the pass where the robot stands, then meet the ball
// on its line and take it.
//  - before the pass: hold the position the robot had when the tactic started, facing the ball
//    (the passer aims at the robot: moving would spoil its aim);
//  - the pass: the ball moves toward the robot (faster than pass_speed_mps, its line within
//    lane_half_width_m of the robot); from then on the Receive machine meets it at the robot's
//    projection on the ball's path (params.target_m: the projection of its front, where ball and
//    kicker plate meet), facing the ball; the pass stays seen while
//    the ball keeps coming (end_speed_mps), so one noisy frame does not drop it;
//  - a pass that stops short: the robot goes and collects the ball (MoveBall, no kick);
//  - succeeded when the ball is at the robot (ball_handling.h's ball_at_robot: within 0.12 m
//    and slow relative to it, or on its dribbler); failed when the ball, after the pass was seen,
//    is passed_m beyond the robot along the pass and still moving.
// During a stoppage it holds its position outside the 500 mm circle.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"

namespace stp::tactics {

struct ReceiveConfig {
  double pass_speed_mps = 0.5;     // a ball coming faster than this is a pass
  double lane_half_width_m = 0.5;  // ... if its line passes this near the robot
  double end_speed_mps = 0.2;      // a pass slower than this has stopped
  double passed_m = 0.25;          // the ball this far beyond the robot along the pass: missed
  BallHandlingConfig handling;
  bool operator==(const ReceiveConfig&) const = default;
};

class ReceivePass : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit ReceivePass(ReceiveConfig config = {});
  std::string_view name() const override { return "receive_pass"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

  // The ball is coming now (the Receive machine runs).
  bool ball_coming() const { return coming_; }

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  ReceiveConfig config_;
  std::optional<Vec2> hold_m_;  // where the robot waits for the pass
  bool coming_ = false;
  std::optional<Vec2> pass_dir_;  // the ball's direction while it was coming
  PossessionLoss loss_;
};

}  // namespace stp::tactics

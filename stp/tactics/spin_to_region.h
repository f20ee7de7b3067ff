// The `spin_to_region <region>` tactic (paper, Table 2, active; Table 11: the SpinAtBall skill):
// as dribble_to_region, but the ball is sent toward the region by spinning with it on the
// dribbler (the skill's SpinAtBall turns sharply and lets the ball fly off), the way to get a
// ball off a wall or away from a marker in one motion. The MoveBall machine (which holds
// SpinAtBall) with TacticKind::kSpin and no kick, toward the region's point chosen by the
// sample-based target evaluation (section 4.3, eval::sample_target with its alpha hysteresis)
// with the objective spin_region_value: a ball spun off runs free, so the point is good when
// one of ours gets to it before any opponent and nobody stands on the way to it:
//
//   value(p) = race_weight * clamp((opp(p) - own(p)) / race_m, -1, 1)   who gets there first
//            - lane_weight * sum of opponents near the line from the ball to p
//            + progress_weight * (p.x - ball.x) / field length            toward their goal
//            - distance_weight_per_m * |p - ball|                         a spin is short
//
// (opp, own: the nearest opponent's and the nearest teammate's distance to p, the spinner not
// counted; points made legal for the ball first). Succeeded when the ball is in the region, or
// when it has left the robot faster than the watch's min_speed_mps toward the point (the
// region's angular size seen from the ball, at least min_tolerance_rad, as the tolerance).
// Waits off the ball during stoppages.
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

struct SpinToRegionConfig {
  double min_tolerance_rad = 0.2;
  double race_weight = 1.0;
  double race_m = 0.5;  // half a metre's lead in the race for the ball is a sure one
  // An opponent within lane_m of the ball's line cuts it out (a robot's diameter and a half).
  double lane_m = 0.3;
  double lane_weight = 0.5;
  double progress_weight = 0.5;
  double distance_weight_per_m = 0.2;  // a spun ball slows fast: a near point is surer
  eval::SampleConfig sampling;
  BallHandlingConfig handling;
  eval::DribbleTargetConfig legal;  // its wall and defense margins make the centre legal
  // A spun-off ball is slower than a kick.
  KickWatchConfig kick_watch{.near_m = 0.15, .min_speed_mps = 0.5};
  bool operator==(const SpinToRegionConfig&) const = default;
};

// The objective at `p` (as it is) for robot `robot_id` spinning the ball.
double spin_region_value(Vec2 p, const world::Belief& belief, int robot_id,
                         const SpinToRegionConfig& config);

class SpinToRegion : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit SpinToRegion(Region region, SpinToRegionConfig config = {});
  std::string_view name() const override { return "spin_to_region"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  Vec2 target(const world::Belief& belief) const;

  Region region_;
  SpinToRegionConfig config_;
  KickWatch watch_;
  std::optional<Vec2> last_target_;  // the sampled point (raw, in the region)
  PossessionLoss loss_;
};

}  // namespace stp::tactics

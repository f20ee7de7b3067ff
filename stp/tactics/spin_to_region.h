// The `spin_to_region <region>` tactic (paper, Table 2, active; Table 11: the SpinAtBall skill):
// as dribble_to_region, but the ball is sent toward the region by spinning with it on the
// dribbler (the skill's SpinAtBall turns sharply and lets the ball fly off), the way to get a
// ball off a wall or away from a marker in one motion. The MoveBall machine (which holds
// SpinAtBall) with TacticKind::kSpin and no kick, toward the region's centre (legal for the
// ball). Succeeded when the ball is in the region, or when it has left the robot faster than
// the watch's min_speed_mps toward the region (the region's angular size seen from the ball,
// at least min_tolerance_rad, as the tolerance). Waits off the ball during stoppages.
#pragma once

#include <string_view>

#include "stp/eval/dribble_target.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct SpinToRegionConfig {
  double min_tolerance_rad = 0.2;
  BallHandlingConfig handling;
  eval::DribbleTargetConfig legal;  // its wall and defense margins make the centre legal
  // A spun-off ball is slower than a kick.
  KickWatchConfig kick_watch{.near_m = 0.15, .min_speed_mps = 0.5};
  bool operator==(const SpinToRegionConfig&) const = default;
};

class SpinToRegion : public Tactic {
 public:
  explicit SpinToRegion(Region region, SpinToRegionConfig config = {});
  std::string_view name() const override { return "spin_to_region"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 target(const world::Belief& belief) const;

  Region region_;
  SpinToRegionConfig config_;
  KickWatch watch_;
};

}  // namespace stp::tactics

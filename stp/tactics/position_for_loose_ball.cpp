// The position_for_loose_ball tactic; see position_for_loose_ball.h.
#include "stp/tactics/position_for_loose_ball.h"

#include <algorithm>
#include <cstdio>

namespace stp::tactics {

Vec2 PositionForLooseBall::ball_ahead(Vec2 pos_m, Vec2 vel_mps, double t_s, double decel_mps2) {
  const double v = vel_mps.norm();
  if (v <= 0.0 || t_s <= 0.0) return pos_m;
  const double t = decel_mps2 > 0.0 ? std::min(t_s, v / decel_mps2) : t_s;
  const double s = v * t - 0.5 * decel_mps2 * t * t;
  return pos_m + vel_mps * (s / v);
}

PositionForLooseBall::PositionForLooseBall(Region region, PositionForLooseBallConfig config)
    : region_(region), config_(config) {}

TacticOutput PositionForLooseBall::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const eval::BallState ball = ball_state(b);
  const Vec2 ahead =
      ball_ahead(ball.pos_m, ball.vel_mps, config_.lookahead_s, config_.ball_decel_mps2);
  const eval::Objective value = [&](Vec2 p) {
    double nearest = config_.opponent_cap_m;
    for (const world::Opponent& o : b.opponents) nearest = std::min(nearest, (o.pos_m - p).norm());
    return -(p - ahead).norm() + config_.opponent_weight * nearest;
  };
  const RegionSampler::Choice c =
      sampler_.choose(b, region_.resolve(b), value, config_.sampling, ctx.decisions, config_.rules);
  TacticOutput out;
  out.request =
      position_request(b, c.target_m, std::nullopt, Placement::kFieldPlayer, config_.rules);
  out.debug.target_m = c.target_m;
  char note[48];
  std::snprintf(note, sizeof note, "loose ball spot %.2f%s", c.value,
                c.kept_previous ? " kept" : "");
  out.debug.note = note;
  return out;
}

double PositionForLooseBall::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id,
                       sampler_.estimate_target(ctx.belief, region_, config_.rules));
}

TacticDeclaration PositionForLooseBall::declaration() {
  return {.name = "position_for_loose_ball",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<PositionForLooseBall>};
}

}  // namespace stp::tactics

// The position_for_rebound tactic; see position_for_rebound.h.
#include "stp/tactics/position_for_rebound.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "stp/eval/aim.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

PositionForRebound::PositionForRebound(Region region, PositionForReboundConfig config)
    : region_(region), config_(config) {}

TacticOutput PositionForRebound::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const std::vector<eval::Circle> obstacles = other_robots(b, ctx.robot_id);
  const Vec2 ball = ball_state(b).pos_m;
  const eval::Segment goal = their_goal_mouth(b);
  const Vec2 g = goal.midpoint();
  const Vec2 back = ball - g;
  const double out_m = std::min(config_.rebound_distance_m, back.norm());
  const Vec2 rebound = back.norm() > 0.0 ? g + back * (out_m / back.norm()) : g;
  const eval::Segment shot{ball, g};
  const double in_path = b.robot_radius_m + b.ball_radius_m;
  const double two_var = 2.0 * config_.rebound_sigma_m * config_.rebound_sigma_m;
  const eval::Objective value = [&](Vec2 p) {
    if ((p - eval::closest_point(shot, p)).norm() < in_path) return 0.0;
    const std::optional<eval::AimResult> a = eval::aim(p, goal, obstacles);
    const double open = a ? a->width_rad / a->span_rad : 0.0;
    return open * std::exp(-(p - rebound).squared_norm() / two_var);
  };
  const RegionSampler::Choice c =
      sampler_.choose(b, region_.resolve(b), value, config_.sampling, ctx.decisions, config_.rules);
  TacticOutput out;
  out.request =
      position_request(b, c.target_m, std::nullopt, Placement::kFieldPlayer, config_.rules);
  out.request.params.avoid_ball = true;
  out.debug.target_m = c.target_m;
  char note[48];
  std::snprintf(note, sizeof note, "rebound spot %.2f%s", c.value, c.kept_previous ? " kept" : "");
  out.debug.note = note;
  return out;
}

double PositionForRebound::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id,
                       sampler_.estimate_target(ctx.belief, region_, config_.rules));
}

TacticDeclaration PositionForRebound::declaration() {
  return {.name = "position_for_rebound",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<PositionForRebound>};
}

}  // namespace stp::tactics

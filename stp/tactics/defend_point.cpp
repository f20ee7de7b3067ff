// The defend_point tactic; see defend_point.h.
#include "stp/tactics/defend_point.h"

#include <cstdio>
#include <optional>

#include "stp/eval/defend_point.h"

namespace stp::tactics {

DefendPoint::DefendPoint(Coordinate c, double min_m, double max_m, DefendPointConfig config)
    : c_(c), min_m_(min_m), max_m_(max_m), config_(config) {}

DefendPoint::Choice DefendPoint::choose(const world::Belief& belief) const {
  const Vec2 guarded = c_.resolve(belief);
  const Vec2 ball = ball_state(belief).pos_m;
  const double stand_off = belief.robot_radius_m + belief.ball_radius_m + config_.ball_gap_m;
  Choice c;
  Vec2 p;
  if (const std::optional<eval::PointDefense> d =
          eval::defend_point(guarded, ball, min_m_, max_m_, stand_off)) {
    p = d->target_m;
    c.radius_m = d->radius_m;
  } else {
    // No room in front of the point: min out toward the ball, or toward the field's centre
    // when the ball sits on the point itself.
    Vec2 v = ball - guarded;
    if (v.squared_norm() <= 0.0) v = Vec2{0.0, 0.0} - guarded;
    const double n = v.norm();
    p = n > 0.0 ? guarded + v * (min_m_ / n) : guarded;
    c.radius_m = min_m_;
  }
  c.target_m = legal_position(belief, p, Placement::kFieldPlayer, config_.rules);
  return c;
}

TacticOutput DefendPoint::run(const TacticContext& ctx) {
  const Choice c = choose(ctx.belief);
  TacticOutput out;
  out.request = position_request(ctx.belief, c.target_m, std::nullopt, Placement::kFieldPlayer,
                                 config_.rules);
  out.request.machine = skills::Machine::kBlock;
  out.debug.target_m = c.target_m;
  char note[48];
  std::snprintf(note, sizeof note, "defend point r=%.2f", c.radius_m);
  out.debug.note = note;
  return out;
}

double DefendPoint::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, choose(ctx.belief).target_m);
}

TacticDeclaration DefendPoint::declaration() {
  return {.name = "defend_point",
          .kinds = {ParamKind::kCoordinate, ParamKind::kDistance, ParamKind::kDistance},
          .required = 3,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto point = a.get<Coordinate>(0);
            const auto d_min = a.get<double>(1);
            const auto d_max = a.get<double>(2);
            if (!point || !d_min || !d_max) return nullptr;
            return std::make_unique<DefendPoint>(*point, *d_min, *d_max);
          }};
}

}  // namespace stp::tactics

// The defend_zone tactic; see defend_zone.h.
#include "stp/tactics/defend_zone.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace stp::tactics {

namespace {

// Iterations of the golden-section and bisection searches along the segment: 60 halve a 3 m
// segment far below a millimetre.
constexpr int kSearchIterations = 60;

double distance_to_region(const eval::Region& region, Vec2 p) {
  return (region_closest_point(region, p) - p).norm();
}

}  // namespace

Vec2 region_closest_point(const eval::Region& region, Vec2 p) {
  if (const auto* r = std::get_if<eval::RectRegion>(&region)) {
    const Vec2 e = r->axis.b - r->axis.a;
    const double len = e.norm();
    // A zero-length axis is read across x, as region_contains does.
    const Vec2 u = len > 0.0 ? e / len : Vec2{1.0, 0.0};
    const Vec2 n{-u.y, u.x};
    const Vec2 q = p - r->axis.a;
    const double along = std::clamp(q.dot(u), 0.0, len);
    const double half = r->width_m / 2;
    const double across = std::clamp(q.dot(n), -half, half);
    return r->axis.a + u * along + n * across;
  }
  const eval::Circle& c = std::get<eval::CircleRegion>(region).disc;
  const Vec2 v = p - c.centre_m;
  const double d = v.norm();
  if (d <= c.radius_m) return p;
  return c.centre_m + v * (c.radius_m / d);
}

Vec2 zone_defense_point(const eval::Region& zone, Vec2 ball_m, Vec2 goal_m, double stand_off_m) {
  const Vec2 way = goal_m - ball_m;
  const double length = way.norm();
  if (length <= stand_off_m) return region_closest_point(zone, ball_m);
  const auto at = [&](double t) { return ball_m + way * t; };
  const auto gap = [&](double t) { return distance_to_region(zone, at(t)); };
  // The distance from a convex zone is convex along the segment: a golden-section search finds
  // its least value, on [stand-off, goal].
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = stand_off_m / length, hi = 1.0;
  double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
  double ga = gap(a), gb = gap(b);
  for (int i = 0; i < kSearchIterations; ++i) {
    if (ga <= gb) {
      hi = b;
      b = a;
      gb = ga;
      a = hi - phi * (hi - lo);
      ga = gap(a);
    } else {
      lo = a;
      a = b;
      ga = gb;
      b = lo + phi * (hi - lo);
      gb = gap(b);
    }
  }
  const double t_least = (lo + hi) / 2;
  const double t_start = stand_off_m / length;
  if (gap(t_start) <= 0.0) return at(t_start);
  if (gap(t_least) > 1e-9) return region_closest_point(zone, at(t_least));
  // The segment crosses the zone: bisect for its first point inside, from the ball's end.
  double out = t_start, in = t_least;
  for (int i = 0; i < kSearchIterations; ++i) {
    const double mid = (out + in) / 2;
    (gap(mid) <= 1e-9 ? in : out) = mid;
  }
  return region_closest_point(zone, at(in));
}

DefendZone::DefendZone(Region zone, DefendZoneConfig config) : zone_(zone), config_(config) {}

Vec2 DefendZone::choose(const world::Belief& belief) const {
  const eval::Region zone = zone_.resolve(belief);
  const Vec2 ball = ball_state(belief).pos_m;
  const double stand_off = belief.robot_radius_m + belief.ball_radius_m + config_.ball_gap_m;
  const Vec2 p = zone_defense_point(zone, ball, belief.our_goal(), stand_off);
  return legal_position(belief, p, Placement::kFieldPlayer, config_.rules);
}

TacticOutput DefendZone::run(const TacticContext& ctx) {
  const Vec2 target = choose(ctx.belief);
  TacticOutput out;
  out.request =
      position_request(ctx.belief, target, std::nullopt, Placement::kFieldPlayer, config_.rules);
  out.request.machine = skills::Machine::kBlock;
  out.debug.target_m = target;
  out.debug.note = "defend zone";
  return out;
}

double DefendZone::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, choose(ctx.belief));
}

TacticDeclaration DefendZone::declaration() {
  return {.name = "defend_zone",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<DefendZone>};
}

}  // namespace stp::tactics

// The position tactic, the placement rules of the non-active tactics, and the region sampler
// of position_for_*; see position.h.
#include "stp/tactics/position.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

// A defense area grown by `grow` on its field sides, reaching behind the goal line (as the
// navigator's, stp/nav/obstacles.h), and the nearest point outside it. The back face is never
// an exit: behind it is the goal.
Vec2 out_of_defense_area(const sim::wire::FieldGeometry& field, int sign, double grow, Vec2 p) {
  const double line = sign * field.half_length();
  const double front = line - sign * (field.defense_area_depth_m + grow);  // field side
  const double back = line + sign * field.goal_depth_m;
  const double half_w = field.defense_area_width_m / 2 + grow;
  const double lo = std::min(front, back), hi = std::max(front, back);
  if (p.x <= lo || p.x >= hi || std::abs(p.y) >= half_w) return p;
  const double to_front = std::abs(p.x - front);
  const double to_side = half_w - std::abs(p.y);
  if (to_front <= to_side) return {front, p.y};
  return {p.x, p.y >= 0.0 ? half_w : -half_w};
}

// Every rule but the keep-out circle, applied in an order in which no later step can undo an
// earlier one: the defense areas and the restart half-lines lie well inside the walls.
Vec2 static_fix(const world::Belief& b, Vec2 p, Placement who, const PlacementRules& rules) {
  const double r = b.robot_radius_m;
  const double wall_x = b.field.half_length() - r - rules.wall_margin_m;
  const double wall_y = b.field.half_width() - r - rules.wall_margin_m;
  p.x = std::clamp(p.x, -wall_x, wall_x);
  p.y = std::clamp(p.y, -wall_y, wall_y);
  if (who == Placement::kFieldPlayer) {
    const double grow = r + rules.defense_margin_m;
    p = out_of_defense_area(b.field, -1, grow, p);
    p = out_of_defense_area(b.field, +1, grow, p);
  }
  // The restart's rules apply from the stop before it when the team knows what comes
  // (GameState::prepares), so that the robots are in place when it is called.
  const world::GameState& g = b.game;
  if (g.prepares(world::Restart::kKickoff)) {
    p.x = std::min(p.x, -r);  // the whole robot in our half
  }
  if (who == Placement::kFieldPlayer && g.prepares(world::Restart::kPenalty) && b.ball.valid) {
    // The kicking side attacks away from its own robots: ours toward +x, theirs toward -x.
    const double behind = rules.penalty_behind_m + rules.penalty_margin_m;
    if (g.prepares_ours()) {
      p.x = std::min(p.x, b.ball.pos_m.x - behind);
    } else {
      p.x = std::max(p.x, b.ball.pos_m.x + behind);
    }
  }
  return p;
}

bool same(Vec2 a, Vec2 b) {
  return (a - b).squared_norm() <= 1e-18;
}

Vec2 region_centre(const eval::Region& region) {
  if (const auto* r = std::get_if<eval::RectRegion>(&region)) return r->axis.midpoint();
  return std::get<eval::CircleRegion>(region).disc.centre_m;
}

}  // namespace

bool ball_keep_out_applies(const world::Belief& belief, Placement who) {
  const world::GameState& g = belief.game;
  // Their penalty's ball lies 0.45 m from our goal line, nearer than the stop distance to any
  // point of our defense area's mouth: the goalie keeps to its line instead, from the stop on.
  if (who == Placement::kGoalie && g.prepares(world::Restart::kPenalty, false)) return false;
  if (g.run == world::RunState::kStopped) return true;
  return g.restart_pending() && !g.restart_ours;
}

Vec2 legal_position(const world::Belief& belief, Vec2 p, Placement who,
                    const PlacementRules& rules) {
  const Vec2 fixed = static_fix(belief, p, who, rules);
  if (!belief.ball.valid || !ball_keep_out_applies(belief, who)) return fixed;
  const Vec2 ball = belief.ball.pos_m;
  const double keep = rules.stop_keep_out_m + belief.robot_radius_m + rules.keep_out_margin_m;
  const Vec2 away = fixed - ball;
  const double d = away.norm();
  if (d >= keep) return fixed;
  // Straight out from the ball (toward our goal from the ball's very centre, the defensive
  // side), unless that breaks another rule; then the nearest legal point of the circle.
  const Vec2 dir = d > 1e-9 ? away / d : Vec2{-1.0, 0.0};
  const Vec2 radial = static_fix(belief, ball + dir * keep, who, rules);
  if ((radial - ball).norm() >= keep - 1e-9) return radial;
  std::optional<Vec2> best;
  constexpr int kSteps = 72;  // 5 degrees: about 5 cm on the 0.6 m circle
  for (int i = 0; i < kSteps; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSteps;
    const Vec2 c = ball + Vec2{std::cos(a), std::sin(a)} * keep;
    if (!same(static_fix(belief, c, who, rules), c)) continue;
    if (!best || (c - fixed).squared_norm() < (*best - fixed).squared_norm()) best = c;
  }
  return best ? *best : radial;
}

bool is_legal_position(const world::Belief& belief, Vec2 p, Placement who,
                       const PlacementRules& rules) {
  return same(legal_position(belief, p, who, rules), p);
}

eval::BallState ball_state(const world::Belief& belief) {
  if (!belief.ball.valid) return {};
  return {belief.ball.pos_m, belief.ball.vel_mps, belief.ball.pos_cov_m2,
          belief.ball.vel_cov_m2ps2};
}

std::vector<eval::Circle> other_robots(const world::Belief& belief, int robot_id) {
  std::vector<eval::Circle> out;
  const double touching = belief.robot_radius_m + belief.ball_radius_m;
  ObstacleFilter others;
  others.skip_own_id = robot_id;
  for (const eval::Circle& c : robot_circles(belief, others, belief.ball_radius_m)) {
    if (belief.ball.valid && (c.centre_m - belief.ball.pos_m).norm() <= touching) continue;
    out.push_back(c);
  }
  return out;
}

double heading_to_ball(const world::Belief& belief, Vec2 from) {
  const Vec2 d = ball_state(belief).pos_m - from;
  if (d.squared_norm() <= 0.0) return 0.0;
  return std::atan2(d.y, d.x);
}

skills::SkillRequest position_request(const world::Belief& belief, Vec2 target_m,
                                      std::optional<double> theta_rad, Placement who,
                                      const PlacementRules& rules) {
  skills::SkillRequest r;
  r.machine = skills::Machine::kPosition;
  r.params.target_m = target_m;
  r.params.face_ball = !theta_rad.has_value();
  // With face_ball the heading is also written out, for a skill that reads only theta.
  r.params.theta_rad = theta_rad ? *theta_rad : heading_to_ball(belief, target_m);
  r.params.avoid_our_defense_area = who == Placement::kFieldPlayer;
  r.params.ball_keep_out_m = ball_keep_out_applies(belief, who) ? rules.stop_keep_out_m : 0.0;
  return r;
}

bool region_contains(const eval::Region& region, Vec2 p, double tolerance_m) {
  if (const auto* r = std::get_if<eval::RectRegion>(&region)) {
    const Vec2 e = r->axis.b - r->axis.a;
    const double len = e.norm();
    // A zero-length axis samples across (0, 1), as eval::sample_point does.
    const Vec2 u = len > 0.0 ? e / len : Vec2{1.0, 0.0};
    const Vec2 q = p - r->axis.a;
    const double along = q.dot(u), across = std::abs(u.cross(q));
    return along >= -tolerance_m && along <= len + tolerance_m &&
           across <= r->width_m / 2 + tolerance_m;
  }
  const eval::Circle& c = std::get<eval::CircleRegion>(region).disc;
  return (p - c.centre_m).norm() <= c.radius_m + tolerance_m;
}

RegionSampler::Choice RegionSampler::choose(const world::Belief& belief, const eval::Region& region,
                                            const eval::Objective& objective,
                                            const eval::SampleConfig& config,
                                            sim::wire::RandomStream& rng,
                                            const PlacementRules& rules) {
  std::optional<Vec2> previous;
  if (previous_ && region_contains(region, *previous_, 1e-6)) previous = previous_;
  // Valued where the robot would really stand: a sample in a defense area is worth what its
  // edge is worth, so illegal samples neither win nor widen the spread that alpha scales.
  const eval::Objective valued = [&](Vec2 p) {
    return objective(legal_position(belief, p, Placement::kFieldPlayer, rules));
  };
  const std::optional<eval::SampledTarget> s =
      eval::sample_target(region, valued, config, rng, previous);
  const Vec2 raw = s ? s->target_m : region_centre(region);
  previous_ = raw;
  const Vec2 target = legal_position(belief, raw, Placement::kFieldPlayer, rules);
  return {target, s ? s->value : objective(target), s && s->kept_previous};
}

Vec2 RegionSampler::estimate_target(const world::Belief& belief, const Region& region,
                                    const PlacementRules& rules) const {
  const eval::Region resolved = region.resolve(belief);
  const Vec2 raw =
      previous_ && region_contains(resolved, *previous_, 1e-6) ? *previous_ : region.centre(belief);
  return legal_position(belief, raw, Placement::kFieldPlayer, rules);
}

Position::Position(Coordinate c, double theta_rad, PlacementRules rules)
    : c_(c), theta_rad_(theta_rad), rules_(rules) {}

Vec2 Position::target(const world::Belief& belief) const {
  return legal_position(belief, c_.resolve(belief), Placement::kFieldPlayer, rules_);
}

TacticOutput Position::run(const TacticContext& ctx) {
  const Vec2 t = target(ctx.belief);
  TacticOutput out;
  out.request = position_request(ctx.belief, t, theta_rad_, Placement::kFieldPlayer, rules_);
  // Going somewhere is not touching the ball: a robot sent to a pose goes around it.
  out.request.params.avoid_ball = true;
  out.debug.target_m = t;
  out.debug.note = "position";
  return out;
}

double Position::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, target(ctx.belief));
}

TacticDeclaration Position::declaration() {
  return {.name = "position",
          .kinds = {ParamKind::kCoordinate, ParamKind::kAngle},
          .required = 1,
          .defaults = {0.0},
          .aliases = {},
          .make = make_from_coordinate_and_angle<Position>};
}

}  // namespace stp::tactics

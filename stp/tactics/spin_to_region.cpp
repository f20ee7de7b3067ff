// The spin_to_region tactic; see spin_to_region.h.
#include "stp/tactics/spin_to_region.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace stp::tactics {
namespace {

// Half the region's largest extent: how far from its centre the ball may still be in it.
double half_extent(const eval::Region& region) {
  if (const auto* r = std::get_if<eval::RectRegion>(&region)) {
    return std::max(r->axis.length(), r->width_m) / 2;
  }
  return std::get<eval::CircleRegion>(region).disc.radius_m;
}

}  // namespace

SpinToRegion::SpinToRegion(Region region, SpinToRegionConfig config)
    : region_(region), config_(config), watch_(config.kick_watch) {}

Vec2 SpinToRegion::target(const world::Belief& belief) const {
  return eval::legal_dribble_point(region_.centre(belief), belief.field, config_.legal);
}

TacticOutput SpinToRegion::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const Vec2 to = target(b);
  // MoveBall holds SpinAtBall; the ball's heading comes from the spin, not from theta.
  const CarryRequest carry{.machine = skills::Machine::kMoveBall,
                           .tactic = skills::TacticKind::kSpin,
                           .theta_rad = 0.0,
                           .to_is_aim = true,
                           .note = "spin to region"};
  Carry c = carry_ball(b, ctx.robot_id, to, carry, config_.handling);
  if (c.robot == nullptr) return c.output;
  TacticOutput& out = c.output;

  const eval::Region region = region_.resolve(b);
  const double distance = (to - b.ball.pos_m).norm();
  const double tolerance =
      std::max(config_.min_tolerance_rad, distance > 0.0 ? std::atan(half_extent(region) / distance)
                                                         : config_.min_tolerance_rad);
  const bool spun = watch_.update(b, *c.robot, to, tolerance);
  if (spun || region_contains(region, b.ball.pos_m)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = spun ? "spun" : "in region";
  }
  return out;
}

double SpinToRegion::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

}  // namespace stp::tactics

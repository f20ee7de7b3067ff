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
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 to = target(b);
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kSpin;
  p.target_m = to;
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = b.ball.pos_m;
  out.debug.note = "spin to region";

  const eval::Region region = region_.resolve(b);
  const double distance = (to - b.ball.pos_m).norm();
  const double tolerance =
      std::max(config_.min_tolerance_rad, distance > 0.0 ? std::atan(half_extent(region) / distance)
                                                         : config_.min_tolerance_rad);
  const bool spun = watch_.update(b, *me, to, tolerance);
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

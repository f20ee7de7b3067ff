// The dribble_to_region tactic; see dribble_to_region.h.
#include "stp/tactics/dribble_to_region.h"

namespace stp::tactics {

DribbleToRegion::DribbleToRegion(Region region, DribbleToRegionConfig config)
    : region_(region), config_(config) {}

Vec2 DribbleToRegion::target(const world::Belief& belief) const {
  return eval::legal_dribble_point(region_.centre(belief), belief.field, config_.legal);
}

TacticOutput DribbleToRegion::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 to = target(b);
  out.debug.target_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  out.request.machine = skills::Machine::kDribbleToPoint;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kDribble;
  p.target_m = to;
  p.theta_rad = heading_of(b.their_goal() - to);
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.note = "dribble to region";
  if (ball_at_robot(b, *me, config_.handling) &&
      region_contains(region_.resolve(b), b.ball.pos_m)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "in region";
  }
  return out;
}

double DribbleToRegion::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

}  // namespace stp::tactics

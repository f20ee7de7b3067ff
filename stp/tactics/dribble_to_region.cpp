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
  const Vec2 to = target(b);
  // Arriving turned toward their goal, ready for the play's next tactic (usually a shot).
  const CarryRequest carry{.machine = skills::Machine::kDribbleToPoint,
                           .tactic = skills::TacticKind::kDribble,
                           .theta_rad = heading_of(b.their_goal() - to),
                           .to_is_aim = false,
                           .note = "dribble to region"};
  Carry c = carry_ball(b, ctx.robot_id, to, carry, config_.handling);
  if (c.robot != nullptr && ball_at_robot(b, *c.robot, config_.handling) &&
      region_contains(region_.resolve(b), b.ball.pos_m)) {
    c.output.status = TacticStatus::kSucceeded;
    c.output.debug.note = "in region";
  }
  return c.output;
}

double DribbleToRegion::estimated_time_s(const TacticContext& ctx) const {
  return time_to_approach(ctx.belief, ctx.robot_id, target(ctx.belief), config_.handling);
}

}  // namespace stp::tactics

// The dribble_to_shoot tactic; see dribble_to_shoot.h.
#include "stp/tactics/dribble_to_shoot.h"

#include <vector>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

DribbleToShoot::DribbleToShoot(Region region, DribbleToShootConfig config)
    : region_(region), config_(config) {}

TacticOutput DribbleToShoot::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput DribbleToShoot::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const eval::Segment goal = their_goal_mouth(b);
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, region_.centre(b), config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }
  const eval::Region region = region_.resolve(b);
  const std::vector<eval::Circle> obstacles = kick_obstacles(b, me->id);
  std::vector<Vec2> opponents;
  for (const world::Opponent& o : b.opponents) opponents.push_back(o.pos_m);
  const eval::DribbleScene scene{b.ball.pos_m, goal, obstacles, opponents, b.field};
  const auto t = eval::dribble_target(scene, region, config_.dribble, ctx.decisions, last_target_);
  const Vec2 target =
      t ? t->target_m : eval::legal_dribble_point(region_.centre(b), b.field, config_.dribble);
  last_target_ = target;
  // Arrive turned toward the open part of the goal, ready for the shot.
  const auto shot = eval::aim(target, goal, obstacles, config_.aim);
  const Vec2 aim = shot ? shot->target_m : goal.midpoint();

  out.request.machine = skills::Machine::kDribbleToPoint;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kDribble;
  p.target_m = target;
  p.theta_rad = heading_of(aim - target);
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = target;
  out.debug.aim_m = aim;
  out.debug.note = "dribble to shoot";
  if (ball_at_robot(b, *me, config_.handling) &&
      (region_contains(region, b.ball.pos_m) ||
       (b.ball.pos_m - target).norm() <= config_.arrived_m)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "in region";
  }
  return out;
}

double DribbleToShoot::estimated_time_s(const TacticContext& ctx) const {
  const Vec2 to = last_target_ ? *last_target_ : region_.centre(ctx.belief);
  return time_to_approach(ctx.belief, ctx.robot_id, to, config_.handling);
}

TacticDeclaration DribbleToShoot::declaration() {
  return {.name = "dribble_to_shoot",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<DribbleToShoot>};
}

}  // namespace stp::tactics

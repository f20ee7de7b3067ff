// The pass tactic and the two-phase ball model of its kick speed; see pass.h.
#include "stp/tactics/pass.h"

#include <algorithm>
#include <cmath>

#include "stp/eval/deflection.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

double ball_speed_after(double kick_mps, double distance_m, const BallModel& model) {
  if (kick_mps <= 0.0) return 0.0;
  const double d = std::max(0.0, distance_m);
  const double v_roll = model.roll_ratio * kick_mps;
  const double slide_m = (kick_mps * kick_mps - v_roll * v_roll) / (2 * model.slide_decel_mps2);
  if (d <= slide_m) return std::sqrt(kick_mps * kick_mps - 2 * model.slide_decel_mps2 * d);
  const double v2 = v_roll * v_roll - 2 * model.roll_decel_mps2 * (d - slide_m);
  return v2 > 0.0 ? std::sqrt(v2) : 0.0;
}

double kick_speed_for_arrival(double distance_m, double arrival_mps, double max_kick_mps,
                              const BallModel& model) {
  const double d = std::max(0.0, distance_m);
  const double va = std::max(0.0, arrival_mps);
  const double k2 = model.roll_ratio * model.roll_ratio;
  // Arrival while rolling: the slide covers (1 - k^2) v0^2 / (2 a_s), the roll the rest.
  const double rolling =
      std::sqrt((va * va + 2 * model.roll_decel_mps2 * d) /
                (k2 + (1 - k2) * model.roll_decel_mps2 / model.slide_decel_mps2));
  const double v0 = va <= model.roll_ratio * rolling
                        ? rolling
                        : std::sqrt(va * va + 2 * model.slide_decel_mps2 * d);  // still sliding
  return std::min(v0, max_kick_mps);
}

Pass::Pass(RoleRef receiver, PassConfig config)
    : receiver_(receiver), config_(config), watch_(config.kick_watch) {}

TacticOutput Pass::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 ball = b.ball.pos_m;
  const std::optional<int> receiver_id = ctx.roles.robot_of_role(receiver_.role);
  const world::OwnRobot* receiver = receiver_id ? b.robot(*receiver_id) : nullptr;
  if (receiver == nullptr || receiver->id == me->id) {
    const Vec2 t = legal_position(b, behind_ball(ball, b.their_goal(), config_.handling.approach_m),
                                  Placement::kFieldPlayer, config_.handling.placement);
    out.request =
        position_request(b, t, std::nullopt, Placement::kFieldPlayer, config_.handling.placement);
    out.request.params.avoid_ball = true;
    out.debug.target_m = t;
    out.debug.note = "no receiver";
    return out;
  }
  const Vec2 to = receiver->pos_m;
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }

  const std::vector<eval::Circle> obstacles = kick_obstacles(b, me->id, receiver->id);
  const eval::Segment reception = eval::reception_segment(ball, to, b.robot_radius_m);
  const std::optional<eval::AimResult> aim =
      eval::aim(ball, reception, obstacles, config_.aim, last_aim_);
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kPass;
  if (!aim) {
    // Keep the ball where it is, turned toward the receiver, until a lane opens.
    last_aim_.reset();
    out.request.machine = skills::Machine::kDribbleToPoint;
    p.target_m = ball;
    p.theta_rad = heading_of(to - ball);
    p.kick = skills::KickMode::kNoKick;
    out.debug.note = "lane blocked";
  } else {
    last_aim_ = aim->target_m;
    last_tolerance_rad_ = aim_tolerance(aim->width_rad, config_.handling);
    out.request.machine = skills::Machine::kMoveBall;
    p.target_m = aim->target_m;
    p.kick = skills::KickMode::kKickIfWeCan;
    const double travel = (aim->target_m - ball).norm() - kFrontDistance_m - b.ball_radius_m;
    p.kick_speed_mps = kick_speed_for_arrival(travel, config_.arrival_speed_mps,
                                              config_.handling.max_kick_mps, config_.ball);
    p.aim_tolerance_rad = last_tolerance_rad_;
    out.debug.aim_m = aim->target_m;
    out.debug.note = "pass";
  }
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = behind_ball(ball, p.target_m, config_.handling.approach_m);
  // The ball heading for the receiver (its centre; the lane's half-width as the tolerance).
  if (watch_.update(b, *me, to, last_tolerance_rad_)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "passed";
  }
  return out;
}

double Pass::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  Vec2 aim = b.their_goal();
  if (last_aim_) {
    aim = *last_aim_;
  } else if (const std::optional<int> id = ctx.roles.robot_of_role(receiver_.role)) {
    if (const world::OwnRobot* r = b.robot(*id)) aim = r->pos_m;
  }
  return time_to_approach(b, ctx.robot_id, aim, config_.handling);
}

}  // namespace stp::tactics

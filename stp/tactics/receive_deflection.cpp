// The receive_deflection tactic; see receive_deflection.h.
#include "stp/tactics/receive_deflection.h"

#include <cmath>

#include "sim/wire/angle.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

ReceiveDeflection::ReceiveDeflection(ReceiveDeflectionConfig config)
    : config_(config), receive_(config.receive), watch_(config.kick_watch) {}

TacticOutput ReceiveDeflection::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput ReceiveDeflection::decide(const TacticContext& ctx) {
  TacticOutput out = receive_.run(ctx);
  const world::Belief& b = ctx.belief;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr) return out;

  // Where the ball goes next, seen from where the robot will meet it.
  skills::SkillParams& p = out.request.params;
  const Vec2 from = out.debug.target_m ? *out.debug.target_m : me->pos_m;
  const eval::Segment goal = their_goal_mouth(b);
  const auto aim = eval::aim(from, goal, kick_obstacles(b, me->id), config_.aim, last_aim_);
  const Vec2 to = aim ? aim->target_m : goal.midpoint();
  last_aim_ = aim ? std::optional<Vec2>(to) : std::nullopt;
  p.deflect_to_m = to;
  out.debug.aim_m = to;
  if (out.request.machine == skills::Machine::kPosition && b.ball.valid &&
      out.status == TacticStatus::kInProgress) {
    // Waiting: face half-way between the ball and the aim point.
    const double to_ball = heading_of(b.ball.pos_m - from);
    const double to_goal = heading_of(to - from);
    p.face_ball = false;
    p.theta_rad = sim::wire::wrap_angle(to_ball + sim::wire::wrap_angle(to_goal - to_ball) / 2);
  }

  // The deflection itself: the ball leaving the robot toward the goal (the mouth's half-span
  // seen from the ball as the tolerance). It outranks receive_pass's "missed": a ball deflected
  // straight on also ends up beyond the robot along the pass.
  if (b.ball.valid) {
    const double span = std::abs(sim::wire::wrap_angle(heading_of(goal.b - b.ball.pos_m) -
                                                       heading_of(goal.a - b.ball.pos_m)));
    if (watch_.update(b, *me, to, span / 2)) {
      out.status = TacticStatus::kSucceeded;
      out.debug.note = "deflected";
    }
  }
  return out;
}

double ReceiveDeflection::estimated_time_s(const TacticContext& ctx) const {
  return receive_.estimated_time_s(ctx);
}

TacticDeclaration ReceiveDeflection::declaration() {
  return {.name = "receive_deflection",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<ReceiveDeflection>};
}

}  // namespace stp::tactics

// The stop tactic; see stop.h.
#include "stp/tactics/stop.h"

namespace stp::tactics {
namespace {

// The rules without their margins: what a robot already standing must keep to stay put. The
// point it walks to keeps the margins, so tracking noise at a boundary does not set it walking
// again (hysteresis); at a wall the robot's centre cannot come closer than its radius, so a
// centimetre of tracking error there is forgiven.
PlacementRules without_margins(PlacementRules r) {
  r.defense_margin_m = 0.0;
  r.keep_out_margin_m = 0.0;
  r.wall_margin_m = -0.01;
  return r;
}

}  // namespace

Stop::Stop(PlacementRules rules) : rules_(rules) {}

TacticOutput Stop::run(const TacticContext& ctx) {
  TacticOutput out;
  const world::OwnRobot* me = ctx.belief.robot(ctx.robot_id);
  if (me == nullptr) {
    out.debug.note = "stop (not seen)";
    return out;  // the default request is the Stop machine
  }
  if (is_legal_position(ctx.belief, me->pos_m, Placement::kFieldPlayer, without_margins(rules_))) {
    out.request.machine = skills::Machine::kStop;
    out.debug.target_m = me->pos_m;
    out.debug.note = "stop";
    return out;
  }
  const Vec2 legal = legal_position(ctx.belief, me->pos_m, Placement::kFieldPlayer, rules_);
  out.request = position_request(ctx.belief, legal, me->theta_rad, Placement::kFieldPlayer, rules_);
  out.request.params.avoid_ball = true;
  out.debug.target_m = legal;
  out.debug.note = "stop: leave forbidden area";
  return out;
}

double Stop::estimated_time_s(const TacticContext& ctx) const {
  const world::OwnRobot* me = ctx.belief.robot(ctx.robot_id);
  if (me == nullptr) return kUnreachable_s;
  if (is_legal_position(ctx.belief, me->pos_m, Placement::kFieldPlayer, without_margins(rules_))) {
    return 0.0;
  }
  return time_to_reach(ctx.belief, ctx.robot_id,
                       legal_position(ctx.belief, me->pos_m, Placement::kFieldPlayer, rules_));
}

TacticDeclaration Stop::declaration() {
  return {.name = "stop",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {"success", "complete"},
          .make = make_plain<Stop>};
}

}  // namespace stp::tactics

// Position; see position.h.
#include "stp/skills/position.h"

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

double holding_heading(const SkillContext& ctx) {
  if (ctx.params.face_ball && ctx.sensors.ball_valid && ctx.sensors.ball_dist_m > 1e-6)
    return heading_of(ctx.sensors.ball_m - ctx.robot.pos_m);
  return ctx.params.theta_rad;
}

std::optional<Transition> position_transition(const SkillContext&) {
  return std::nullopt;
}

nav::RobotCommand position_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kNavigate;
  c.target_m = ctx.params.target_m;
  c.theta_rad = holding_heading(ctx);
  c.hold_target_m = placement_hold_m(ctx);
  return c;
}

}  // namespace stp::skills

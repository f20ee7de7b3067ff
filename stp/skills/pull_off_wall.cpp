// PullOffWall; see pull_off_wall.h.
#include "stp/skills/pull_off_wall.h"

#include <algorithm>

#include "stp/nav/obstacles.h"
#include "stp/skills/ball_approach.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

namespace {

// Within this of our defense area a pull is turned off any heading toward it.
constexpr double kAreaNear_m = 0.5;

// `away` with its component toward our defense area (team frame: the area in front of the goal
// at -x) removed when the ball is near the area, and straight out into the field if little is
// left. A ball on our end wall between the corner and the area pulls off along the corner's
// bisector, which points at the area's side: the ball was carried over its line, or an opponent
// pushing from behind shoved robot and ball across it, a penalty each time (seen against press).
Vec2 away_from_our_area(const sim::wire::FieldGeometry& field, Vec2 ball, Vec2 away) {
  const nav::Box area = nav::defense_area(field, -1, 0.0, 0.0);
  const Vec2 nearest{std::clamp(ball.x, area.min_m.x, area.max_m.x),
                     std::clamp(ball.y, area.min_m.y, area.max_m.y)};
  const Vec2 to_area = nearest - ball;
  const double dist = to_area.norm();
  if (dist > kAreaNear_m || dist < 1e-9) return away;
  const Vec2 n = to_area / dist;
  const double toward = away.dot(n);
  if (toward <= 0.0) return away;
  const Vec2 kept = away - n * toward;
  return kept.norm() > 0.3 ? kept / kept.norm() : Vec2{1.0, 0.0};
}

}  // namespace

std::optional<Transition> pull_off_wall_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  if (!s.ball_on_front && (s.ball_is_visible || !s.ball_valid))
    return Transition{Skill::kGotoBall, Cause::kBallNotOnFront};
  if (!s.ball_on_front && s.ball_lost) return Transition{Skill::kGotoBall, Cause::kBallLost};
  if (ball_approach(ctx).line_behind_wall_m >= cfg.wall_clearance_m + cfg.pull_clear_margin_m)
    return Transition{Skill::kGotoBall, Cause::kBallOffWall};
  // Something holds the ball (a corner the dribbler cannot pull out of, an opponent on it, a
  // teammate pushing us into the wall): spin it along the wall instead.
  if (const std::optional<Transition> spin = spin_if_pinned(ctx)) return spin;
  if (ctx.time_in_skill_s > cfg.pull_timeout_s)
    return Transition{Skill::kGotoBall, Cause::kTimeout};
  return std::nullopt;
}

nav::RobotCommand pull_off_wall_command(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kMove;
  c.theta_rad = ctx.entry.robot_theta_rad;
  // The bar grips the ball only within dribbler_reach_m of the front (sim/robot.h): a ball on
  // the front but short of the bar is closed in on first, or the robot backs away without it.
  if (!ctx.sensors.ball_on_dribbler) {
    c.target_m = ctx.sensors.ball_m -
                 unit_vector(ctx.robot.theta_rad) * (touch_distance(ctx) - cfg.touch_push_m);
  } else {
    // Straight away from the wall(s) by the ball; straight back if no wall is near any more.
    const Vec2 out = wall_normal(ctx.belief.field, ctx.sensors.ball_m, 0.5);
    const Vec2 away =
        away_from_our_area(ctx.belief.field, ctx.sensors.ball_m,
                           out.norm() > 0.5 ? -out : -unit_vector(ctx.robot.theta_rad));
    c.target_m = ctx.robot.pos_m + away * cfg.pull_step_m;
  }
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  c.dribble = true;
  cap_speed(c, cfg.pull_speed_mps);
  cap_omega(c, cfg.dribble_max_omega_radps);
  return c;
}

}  // namespace stp::skills

// The approach geometry; see ball_approach.h.
#include "stp/skills/ball_approach.h"

#include <algorithm>
#include <cmath>

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

namespace {

// Where the ball will be when the robot reaches it: a straight-line lead, bounded, kept inside
// the walls (a ball rolling at a wall stops or bounces there).
Vec2 meeting_point(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  if (s.ball_speed_mps < 0.05) return s.ball_m;
  const double t =
      std::min(s.ball_dist_m / ctx.config.intercept_speed_mps, ctx.config.intercept_max_s);
  const Vec2 p = s.ball_m + s.ball_vel_mps * t;
  const double r = ctx.belief.ball_radius_m;
  return {std::clamp(p.x, -ctx.belief.field.half_length() + r, ctx.belief.field.half_length() - r),
          std::clamp(p.y, -ctx.belief.field.half_width() + r, ctx.belief.field.half_width() - r)};
}

// The push direction along the target line; without a target (or with the ball on it), the
// final heading (DribbleToPoint) or straight on from the robot.
Vec2 line_direction(const SkillContext& ctx, Vec2 ball) {
  const Vec2 straight_on = normalized_or(ball - ctx.robot.pos_m, unit_vector(ctx.robot.theta_rad));
  const std::optional<Vec2>& aim = ctx.sensors.aim_target_m;
  if (aim && (*aim - ball).norm() > 0.05) return normalized_or(*aim - ball, straight_on);
  if (ctx.machine == Machine::kDribbleToPoint) return unit_vector(ctx.params.theta_rad);
  return straight_on;
}

}  // namespace

BallApproach ball_approach(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  const double touch = touch_distance(ctx);
  const double stage = touch + cfg.approach_gap_m;
  BallApproach a;
  a.ball_m = meeting_point(ctx);
  a.dir = line_direction(ctx, a.ball_m);
  const Vec2 line_behind = a.ball_m - a.dir * stage;
  a.line_behind_wall_m = distance_from_wall(ctx.belief.field, line_behind);
  if (a.line_behind_wall_m < cfg.wall_clearance_m) {
    const Vec2 n = wall_normal(ctx.belief.field, a.ball_m, stage + cfg.wall_clearance_m);
    if (n.norm() > 0.5) {
      a.dir = n;
      a.against_wall = true;
    }
  }
  a.behind_m = a.ball_m - a.dir * stage;
  a.touch_m = a.ball_m - a.dir * touch;
  const Vec2 rel = ctx.robot.pos_m - a.ball_m;
  a.along_m = rel.dot(a.dir);
  a.side_m = a.dir.cross(rel);
  a.cone_angle_rad = std::atan2(std::abs(a.side_m), -a.along_m);
  return a;
}

}  // namespace stp::skills

// The approach geometry; see ball_approach.h.
#include "stp/skills/ball_approach.h"

#include <algorithm>
#include <cmath>

#include "stp/skills/skill_geometry.h"
#include "stp/world/defense_area.h"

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

// A field robot's centre at `p` would be inside a defense area's keep-out (the navigator keeps
// a field robot's centre out of the area grown by its radius and its defense margin).
bool in_area_keep_out(const SkillContext& ctx, Vec2 p) {
  if (ctx.machine == Machine::kGoalie) return false;
  const world::Belief& b = ctx.belief;
  const double keep_out = b.robot_radius_m + ctx.config.approach_area_margin_m;
  return world::in_defense_area(b.field, p, -1, keep_out) ||
         world::in_defense_area(b.field, p, 1, keep_out);
}

// A robot standing at `p` (its centre) is clear of every other robot's body by
// approach_robot_margin_m, inside the walls, and, unless it is the goalie, out of both defense
// areas' keep-out (the navigator keeps a field robot's centre out of the area grown by its
// radius and its defense margin).
bool standable(const SkillContext& ctx, Vec2 p, double wall_m) {
  const world::Belief& b = ctx.belief;
  const double apart = 2 * b.robot_radius_m + ctx.config.approach_robot_margin_m;
  return distance_from_wall(b.field, p) >= wall_m &&
         segment_clear_of_robots(b, ctx.robot.id, p, p, apart) && !in_area_keep_out(ctx, p);
}

// The approach along `dir` can be driven: its staging and touching points can be stood on.
bool open_approach(const SkillContext& ctx, Vec2 ball, Vec2 dir, double stage, double touch) {
  const double r = ctx.belief.robot_radius_m;
  // The touching point may be a little nearer a wall than the radius: the front is flat.
  return standable(ctx, ball - dir * touch, r - ctx.config.approach_wall_margin_m) &&
         standable(ctx, ball - dir * stage, r + ctx.config.approach_wall_margin_m);
}

// `dir`, or when its approach is blocked (a teammate or an opponent standing there, the
// defense area's keep-out, a wall) the nearest direction turned from it by up to
// approach_turn_max_rad whose approach is open; on a tie the side the robot is on. A blocked
// staging point otherwise holds the robot beside it, waiting for a way in that never opens.
Vec2 open_direction(const SkillContext& ctx, Vec2 ball, Vec2 dir, double stage, double touch) {
  const SkillConfig& cfg = ctx.config;
  if (open_approach(ctx, ball, dir, stage, touch)) return dir;
  // Turning dir by +a turns the staging point (at -dir) by +a too: toward the robot when the
  // robot is clockwise of dir, i.e. on its right.
  const double side = dir.cross(ctx.robot.pos_m - ball) >= 0 ? -1.0 : 1.0;
  const double base = heading_of(dir);
  const int steps =
      static_cast<int>(std::floor(cfg.approach_turn_max_rad / cfg.approach_turn_step_rad + 1e-6));
  for (int k = 1; k <= steps; ++k) {
    for (const double s : {side, -side}) {
      const Vec2 d = unit_vector(base + s * k * cfg.approach_turn_step_rad);
      if (open_approach(ctx, ball, d, stage, touch)) return d;
    }
  }
  return dir;
}

}  // namespace

bool pushes_at_our_goal(const SkillContext& ctx, const BallApproach& a) {
  const double half_mouth = ctx.belief.field.goal_width_m / 2 + ctx.config.goalie_mouth_margin_m;
  return a.dir.x < 0.0 && std::abs(a.ball_m.y) <= half_mouth;
}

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
  // Only a ball at a wall or by a defense area: in the open, a robot in the way moves on or
  // the ball does, and turning the approach there turns a pass or a shot away from its aim
  // (passes completed against man_to_man fell from 70 % to 44 % with every approach turned).
  if (a.against_wall || in_area_keep_out(ctx, a.ball_m - a.dir * stage) ||
      in_area_keep_out(ctx, a.ball_m - a.dir * touch))
    a.dir = open_direction(ctx, a.ball_m, a.dir, stage, touch);
  a.behind_m = a.ball_m - a.dir * stage;
  a.touch_m = a.ball_m - a.dir * touch;
  const Vec2 rel = ctx.robot.pos_m - a.ball_m;
  a.along_m = rel.dot(a.dir);
  a.side_m = a.dir.cross(rel);
  a.cone_angle_rad = std::atan2(std::abs(a.side_m), -a.along_m);
  return a;
}

}  // namespace stp::skills

// ReceiveBall; see receive_ball.h.
#include "stp/skills/receive_ball.h"

#include <algorithm>
#include <cmath>

#include "stp/skills/goto_ball.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> receive_ball_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  // Near and no longer coming (it stopped short, or bounced off the front): go and get it.
  const Vec2 to_robot = normalized_or(ctx.robot.pos_m - s.ball_m, Vec2{});
  if (s.ball_valid && !s.ball_on_front && s.ball_vel_mps.dot(to_robot) < cfg.receive_moving_mps &&
      s.ball_dist_m < cfg.receive_near_m)
    return Transition{Skill::kGotoBall, Cause::kBallStopped};
  return std::nullopt;
}

namespace {

// The direction the robot's front faces at `from` to send a ball arriving from `incoming` (the
// unit direction toward the ball) on to `deflect_to` (one_touch_incoming_weight).
Vec2 one_touch_face(Vec2 incoming, Vec2 from, std::optional<Vec2> deflect_to,
                    const SkillConfig& cfg) {
  if (!deflect_to) return incoming;
  const Vec2 out = normalized_or(*deflect_to - from, incoming);
  const Vec2 face = normalized_or(out + incoming * cfg.one_touch_incoming_weight, incoming);
  const double in_heading = heading_of(incoming);
  return unit_vector(turn_toward(in_heading, heading_of(face), cfg.one_touch_max_rad));
}

}  // namespace

nav::RobotCommand receive_ball_command(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  const std::optional<Vec2>& deflect = ctx.params.deflect_to_m;
  if (s.ball_on_dribbler && !deflect) return hold_ball_command(ctx);  // settled
  nav::RobotCommand c = base_command(ctx);
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  const Vec2 to_robot = normalized_or(ctx.robot.pos_m - s.ball_m, Vec2{});
  const double coming = s.ball_valid ? s.ball_vel_mps.dot(to_robot) : 0.0;
  if (s.ball_valid && coming >= cfg.receive_moving_mps) {
    const Vec2 v = s.ball_vel_mps / s.ball_speed_mps;
    const double touch = touch_distance(ctx);
    // The point of the path whose touching position (the centre `touch` behind the front) is
    // nearest the robot: projecting the centre itself would put the target `touch` further
    // along the path every frame, and the robot would run away from the ball.
    const auto meet_for = [&](Vec2 face) {
      const double along = std::max(0.0, (ctx.robot.pos_m + face * touch - s.ball_m).dot(v));
      const Vec2 p = s.ball_m + v * along;
      const double r = ctx.belief.robot_radius_m;
      const sim::wire::FieldGeometry& f = ctx.belief.field;
      return Vec2{std::clamp(p.x, -f.half_length() + r, f.half_length() - r),
                  std::clamp(p.y, -f.half_width() + r, f.half_width() - r)};
    };
    // The aim depends on where the ball is met and that on the aim: a few rounds settle both
    // (each shrinks the error some twenty times).
    Vec2 face = -v;
    Vec2 meet = meet_for(face);
    for (int i = 0; deflect && i < 3; ++i) {
      face = one_touch_face(-v, meet, deflect, cfg);
      meet = meet_for(face);
    }
    c.theta_rad = heading_of(face);
    c.target_m = meet - face * touch;
    // Give way along the path just before the ball arrives (settling only).
    const double arrival_s = (meet - s.ball_m).norm() / s.ball_speed_mps;
    if (!deflect && arrival_s <= cfg.receive_cushion_s) c.target_m += v * cfg.receive_cushion_m;
    c.mode = (c.target_m - ctx.robot.pos_m).norm() <= cfg.receive_move_m
                 ? nav::CommandMode::kMove
                 : nav::CommandMode::kNavigate;
  } else {
    const Vec2 wait = ctx.params.target_m;
    const Vec2 to_ball = normalized_or(s.ball_m - wait, unit_vector(ctx.params.theta_rad));
    c.theta_rad = s.ball_valid ? heading_of(one_touch_face(to_ball, wait, deflect, cfg))
                               : ctx.params.theta_rad;
    c.target_m = wait;
    c.mode = nav::CommandMode::kNavigate;
  }
  if (deflect) {
    c.kick_speed_mps = std::clamp(ctx.params.kick_speed_mps, 0.0, cfg.kick_speed_max_mps);
  } else {
    c.dribble = true;
  }
  return c;
}

}  // namespace stp::skills

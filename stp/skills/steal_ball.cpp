// StealBall; see steal_ball.h.
#include "stp/skills/steal_ball.h"

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> steal_ball_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  if (!s.ball_valid || s.ball_dist_m > ctx.config.steal_release_m)
    return Transition{Skill::kGotoBall, Cause::kBallAwayFromMe};
  if (!s.opponent_on_ball) return Transition{Skill::kGotoBall, Cause::kBallAwayFromOpp};
  if (const std::optional<Transition> spin = spin_if_pinned(ctx)) return spin;
  if (ctx.time_in_skill_s > ctx.config.steal_timeout_s)
    return Transition{Skill::kGotoBall, Cause::kTimeout};
  return std::nullopt;
}

namespace {

// The side to come in from: perpendicular to the opponent's line to the ball, on the side that
// sends the ball toward the target, unless the staging point there is against a wall (a ball
// held along a wall or in a corner) and the other side's is not.
Vec2 steal_side(const SkillContext& ctx, Vec2 opp_line, double stage_m) {
  const Vec2 ball = ctx.sensors.ball_m;
  const Vec2 target_dir = unit_vector(aim_heading(ctx, 0.0));
  Vec2 n{-opp_line.y, opp_line.x};
  if (n.dot(target_dir) < 0) n = -n;
  const auto clear = [&](Vec2 side) {
    return distance_from_wall(ctx.belief.field, ball - side * stage_m) >=
           ctx.config.wall_clearance_m;
  };
  if (!clear(n) && clear(-n)) n = -n;
  return n;
}

}  // namespace

nav::RobotCommand steal_ball_command(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  if (!s.ball_valid) return c;
  const world::Opponent* opp =
      s.opponent_on_ball ? ctx.belief.opponent(*s.opponent_on_ball) : nullptr;
  const Vec2 ball = s.ball_m;
  // The opponent's line to the ball; without an opponent, straight on from the robot.
  const Vec2 opp_line = normalized_or(opp ? ball - opp->pos_m : ball - ctx.robot.pos_m,
                                      unit_vector(ctx.robot.theta_rad));
  const double touch = touch_distance(ctx);
  // Near the ball, not in front of the opponent's dribbler and not sending the ball toward our
  // own goal, straight into the ball from where we are: an opponent that turns and drifts with
  // the ball moves the side staging point round faster than we can follow, and any blow off its
  // line strips the ball (the dribbler holds it with 0.25 N, sim/robot.h).
  const Vec2 to_ball = ball - ctx.robot.pos_m;
  const Vec2 direct = normalized_or(to_ball, opp_line);
  const Vec2 to_our_goal = normalized_or(ctx.belief.our_goal() - ball, Vec2{-1.0, 0.0});
  const bool hit_now = to_ball.norm() <= cfg.steal_direct_m &&
                       direct.dot(opp_line) >= -cfg.steal_front_cos &&
                       direct.dot(to_our_goal) <= cfg.steal_front_cos;
  const Vec2 n = hit_now ? direct : steal_side(ctx, opp_line, touch + cfg.approach_gap_m);
  c.theta_rad = heading_of(n);
  const bool on_our_side = hit_now || (ctx.robot.pos_m - ball).dot(n) <= -0.5 * touch;
  // Along a wall both sides may be against it: the robot then comes in along the wall, its
  // centre wall_clearance_m off it, and its front's shoulder (its round side, the contacts
  // being frictionless) pushes the ball along the wall, away from the opponent.
  const sim::wire::FieldGeometry& field = ctx.belief.field;
  if (on_our_side) {
    c.mode = nav::CommandMode::kMove;
    c.target_m = keep_off_walls(field, ball + n * cfg.steal_through_m, cfg.wall_clearance_m);
    c.avoid_ball = false;
    c.ball_margin_m = 0.0;
    c.dribble = true;
    cap_speed(c, cfg.steal_speed_mps);
  } else {
    c.mode = nav::CommandMode::kNavigate;
    c.target_m =
        keep_off_walls(field, ball - n * (touch + cfg.approach_gap_m), cfg.wall_clearance_m);
    c.avoid_ball = true;
    c.ball_margin_m = cfg.ball_avoid_margin_m;
  }
  return c;
}

}  // namespace stp::skills

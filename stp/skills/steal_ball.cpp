// StealBall; see steal_ball.h.
#include "stp/skills/steal_ball.h"

#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Transition> steal_ball_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  if (!s.ball_valid || s.ball_dist_m > ctx.config.steal_release_m)
    return Transition{Skill::kGotoBall, Cause::kBallAwayFromMe};
  if (!s.opponent_on_ball) return Transition{Skill::kGotoBall, Cause::kBallAwayFromOpp};
  return std::nullopt;
}

RobotCommand steal_ball_command(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  RobotCommand c = base_command(ctx);
  if (!s.ball_valid) return c;
  const world::Opponent* opp =
      s.opponent_on_ball ? ctx.belief.opponent(*s.opponent_on_ball) : nullptr;
  const Vec2 ball = s.ball_m;
  const Vec2 target_dir = unit_vector(aim_heading(ctx, 0.0));
  // The opponent's line to the ball; without an opponent, straight on from the robot.
  const Vec2 opp_line = normalized_or(opp ? ball - opp->pos_m : ball - ctx.robot.pos_m,
                                      unit_vector(ctx.robot.theta_rad));
  Vec2 n{-opp_line.y, opp_line.x};
  if (n.dot(target_dir) < 0) n = -n;
  c.theta_rad = heading_of(n);
  const double touch = touch_distance(ctx);
  const bool on_our_side = (ctx.robot.pos_m - ball).dot(n) <= -0.5 * touch;
  if (on_our_side) {
    c.mode = CommandMode::kMove;
    c.target_m = ball + n * cfg.steal_through_m;
    c.avoid_ball = false;
    c.ball_margin_m = 0.0;
    c.dribble = true;
    cap_speed(c, cfg.steal_speed_mps);
  } else {
    c.mode = CommandMode::kNavigate;
    c.target_m = ball - n * (touch + cfg.approach_gap_m);
    c.avoid_ball = true;
    c.ball_margin_m = cfg.ball_avoid_margin_m;
  }
  return c;
}

}  // namespace stp::skills

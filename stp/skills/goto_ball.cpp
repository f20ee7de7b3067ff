// GotoBall; see goto_ball.h.
#include "stp/skills/goto_ball.h"

#include <cmath>

#include "sim/wire/angle.h"
#include "stp/skills/ball_approach.h"
#include "stp/skills/skill_geometry.h"
#include "stp/world/defense_area.h"

namespace stp::skills {

namespace {

bool centred_on_front(const SkillContext& ctx) {
  return ctx.sensors.ball_on_front &&
         (ctx.sensors.ball_held ||
          std::abs(ctx.sensors.ball_local_m.y) <= ctx.config.drive_enter_side_m);
}

// Table 4's "robot_distance_from_wall < THRESHOLD AND robot_s_tuck", beside the ball.
bool stuck_at_wall_by_ball(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const double surface_gap = s.ball_dist_m - ctx.belief.robot_radius_m - ctx.belief.ball_radius_m;
  return !s.ball_on_front && s.robot_distance_from_wall_m < ctx.config.spin_wall_m &&
         s.robot_stuck && ctx.time_in_skill_s >= ctx.config.stuck_s &&
         surface_gap <= ctx.config.spin_near_ball_m;
}

// Lined up right behind a ball near the target: pushing it there beats settling it first.
bool can_bump(const SkillContext& ctx, const BallApproach& a) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  if (ctx.params.kick == KickMode::kNoKick || s.ball_on_front || a.against_wall) return false;
  if (!s.aim_target_m) return false;
  const bool near_target = (*s.aim_target_m - s.ball_m).norm() <= cfg.bump_enter_m;
  const bool wants_bump = ctx.params.tactic == TacticKind::kCharge ||
                          (ctx.params.tactic == TacticKind::kShoot && near_target);
  const double heading_err = sim::wire::wrap_angle(heading_of(a.dir) - ctx.robot.theta_rad);
  return wants_bump && a.cone_angle_rad <= cfg.bump_cone_rad &&
         std::abs(heading_err) <= cfg.bump_cone_rad && s.ball_front_gap_m <= cfg.bump_reach_m;
}

// GotoBall came back from `s` (not by the tactic's command) less than reentry_hold_s ago: the
// predicate that handed over to `s` may flicker on a ball at the edge of its threshold.
bool just_left(const SkillContext& ctx, Skill s) {
  return ctx.entry.from == s && ctx.entry.cause != Cause::kCommand &&
         ctx.time_in_skill_s < ctx.config.reentry_hold_s;
}

// After a spin that did not free the ball (SpinAtBall's Timeout), back off first.
bool backing_off(const SkillContext& ctx) {
  return ctx.entry.from == Skill::kSpinAtBall && ctx.entry.cause == Cause::kTimeout &&
         ctx.time_in_skill_s < ctx.config.spin_backoff_s;
}

nav::RobotCommand back_off_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  const Vec2 ball = ctx.sensors.ball_m;
  const Vec2 away = normalized_or(ctx.robot.pos_m - ball, -unit_vector(ctx.robot.theta_rad));
  c.mode = nav::CommandMode::kMove;
  c.target_m = ball + away * (touch_distance(ctx) + ctx.config.spin_backoff_m);
  c.theta_rad = heading_of(-away);
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  return c;
}

double coming_speed(const SkillContext& ctx) {
  const Vec2 to_robot = normalized_or(ctx.robot.pos_m - ctx.sensors.ball_m, Vec2{});
  return ctx.sensors.ball_vel_mps.dot(to_robot);
}

}  // namespace

nav::RobotCommand hold_ball_command(const SkillContext& ctx) {
  nav::RobotCommand c = base_command(ctx);
  c.mode = nav::CommandMode::kMove;
  c.theta_rad = ctx.robot.theta_rad;
  c.target_m = ctx.sensors.ball_m - unit_vector(ctx.robot.theta_rad) * touch_distance(ctx);
  c.avoid_ball = false;
  c.ball_margin_m = 0.0;
  c.dribble = true;
  cap_speed(c, ctx.config.dribble_max_speed_mps);
  cap_omega(c, ctx.config.dribble_max_omega_radps);
  return c;
}

std::optional<Transition> goto_ball_transition(const SkillContext& ctx) {
  const BallSensors& s = ctx.sensors;
  const SkillConfig& cfg = ctx.config;
  if (!s.ball_valid) return std::nullopt;
  switch (ctx.machine) {
    case Machine::kMoveBall: {
      if (s.can_kick && s.shot_is_good) return Transition{Skill::kKick, Cause::kGotAShot};
      if (backing_off(ctx)) return std::nullopt;
      const BallApproach a = ball_approach(ctx);
      if (s.ball_on_front && a.against_wall) {
        if (just_left(ctx, Skill::kPullOffWall)) return std::nullopt;
        return Transition{Skill::kPullOffWall, Cause::kBallOnWall};
      }
      if (centred_on_front(ctx)) return Transition{Skill::kDriveToGoal, Cause::kWithinDriveRange};
      if (s.opponent_on_ball && !s.ball_on_front && s.ball_dist_m <= cfg.steal_engage_m &&
          !just_left(ctx, Skill::kStealBall))
        return Transition{Skill::kStealBall, Cause::kCanSteal};
      if (stuck_at_wall_by_ball(ctx)) return Transition{Skill::kSpinAtBall, Cause::kSpinOffWall};
      if (const std::optional<Transition> spin = spin_if_pinned(ctx)) return spin;
      if (can_bump(ctx, a)) return Transition{Skill::kBumpToGoal, Cause::kCanBump};
      return std::nullopt;
    }
    case Machine::kDribbleToPoint: {
      if (backing_off(ctx)) return std::nullopt;
      const BallApproach a = ball_approach(ctx);
      if (s.ball_on_front && a.against_wall) {
        if (just_left(ctx, Skill::kPullOffWall)) return std::nullopt;
        return Transition{Skill::kPullOffWall, Cause::kBallOnWall};
      }
      if (centred_on_front(ctx)) return Transition{Skill::kDribbleToPosition, Cause::kGotBall};
      return spin_if_pinned(ctx);
    }
    case Machine::kReceive:
      if (coming_speed(ctx) >= cfg.receive_coming_mps)
        return Transition{Skill::kReceiveBall, Cause::kBallComing};
      if (s.ball_dist_m > cfg.receive_far_m)
        return Transition{Skill::kReceiveBall, Cause::kBallAwayFromMe};
      return std::nullopt;
    case Machine::kGoalie:
      if (s.can_kick && s.shot_is_good) return Transition{Skill::kKick, Cause::kGotAShot};
      if (ctx.belief.game.run != world::RunState::kRunning ||
          !world::in_defense_area(ctx.belief.field, s.ball_m, -1, cfg.goalie_area_margin_m))
        return Transition{Skill::kBlock, Cause::kBallLeftDefenseArea};
      if (!s.ball_on_front && s.ball_speed_mps > cfg.goalie_clear_exit_mps)
        return Transition{Skill::kBlock, Cause::kBallMoving};
      if (pushes_at_our_goal(ctx, ball_approach(ctx)))
        return Transition{Skill::kBlock, Cause::kBallAtOurGoal};
      return std::nullopt;
    case Machine::kStop:
    case Machine::kVelocity:
    case Machine::kPosition:
    case Machine::kBlock:
      return std::nullopt;
  }
  return std::nullopt;
}

nav::RobotCommand goto_ball_command(const SkillContext& ctx) {
  const SkillConfig& cfg = ctx.config;
  nav::RobotCommand c = base_command(ctx);
  if (!ctx.sensors.ball_valid) return c;  // nothing to go to: stand still
  // Receiving, GotoBall is where the ball ends: hold it on the bar, do not push it on.
  if (ctx.machine == Machine::kReceive && ctx.sensors.ball_on_dribbler)
    return hold_ball_command(ctx);
  if (backing_off(ctx)) return back_off_command(ctx);
  const BallApproach a = ball_approach(ctx);
  c.theta_rad = heading_of(a.dir);
  const double heading_err = sim::wire::wrap_angle(c.theta_rad - ctx.robot.theta_rad);
  const double dist = (ctx.robot.pos_m - a.ball_m).norm();
  const bool final_approach = a.cone_angle_rad <= cfg.approach_cone_rad &&
                              std::abs(heading_err) <= cfg.approach_heading_rad &&
                              dist <= cfg.final_approach_m;
  if (final_approach) {
    // The funnel: a point on the line, further back the further the robot is off it.
    const double back =
        touch_distance(ctx) - cfg.touch_push_m + cfg.approach_funnel_gain * std::abs(a.side_m);
    c.mode = nav::CommandMode::kMove;
    c.target_m = a.ball_m - a.dir * back;
    c.avoid_ball = false;
    c.ball_margin_m = 0.0;
    c.dribble = ctx.sensors.ball_dist_m <= cfg.dribble_on_m;
    cap_speed(c, cfg.approach_speed_mps);
  } else {
    c.mode = nav::CommandMode::kNavigate;
    c.target_m = a.behind_m;
    c.avoid_ball = true;
    c.ball_margin_m = cfg.ball_avoid_margin_m;
  }
  return c;
}

}  // namespace stp::skills

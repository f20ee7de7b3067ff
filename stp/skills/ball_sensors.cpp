// The per-frame skill sensors; see ball_sensors.h.
#include "stp/skills/ball_sensors.h"

#include <algorithm>
#include <cmath>

#include "sim/wire/angle.h"
#include "stp/skills/skill_geometry.h"

namespace stp::skills {

std::optional<Vec2> aim_target(Machine machine, const SkillParams& params,
                               const world::Belief& belief, const SkillConfig& config) {
  switch (machine) {
    case Machine::kMoveBall:
    case Machine::kDribbleToPoint:
      return params.target_m;
    case Machine::kReceive:
      return params.deflect_to_m;
    case Machine::kGoalie: {
      if (params.clear_to_m) return *params.clear_to_m;
      const Vec2 ball = belief.ball.pos_m;
      const Vec2 away = normalized_or(ball - belief.our_goal(), Vec2{1.0, 0.0});
      return ball + away * config.goalie_clear_distance_m;
    }
    case Machine::kStop:
    case Machine::kVelocity:
    case Machine::kPosition:
    case Machine::kBlock:
      return std::nullopt;
  }
  return std::nullopt;
}

double shot_tolerance(Machine machine, const SkillParams& params, const SkillConfig& config) {
  if (machine == Machine::kGoalie || params.kick == KickMode::kKickAnywhere)
    return std::max(params.aim_tolerance_rad, config.clear_tolerance_rad);
  return params.aim_tolerance_rad;
}

namespace {

bool shooting_machine(Machine machine, const SkillParams& params) {
  if (machine == Machine::kGoalie) return true;
  return machine == Machine::kMoveBall && params.kick != KickMode::kNoKick;
}

void opponent_sensors(const world::Belief& belief, const SkillConfig& config,
                      const BallSensors* previous, BallSensors& s) {
  const double reach = belief.robot_radius_m + belief.ball_radius_m;
  std::optional<int> nearest;
  for (const world::Opponent& o : belief.opponents) {
    const double gap = (o.pos_m - s.ball_m).norm() - reach;
    if (gap < s.opponent_ball_gap_m) {
      s.opponent_ball_gap_m = gap;
      nearest = o.track_id;
    }
  }
  const bool was_on = previous != nullptr && previous->opponent_on_ball.has_value();
  const double limit = was_on ? config.opponent_off_ball_gap_m : config.opponent_on_ball_gap_m;
  if (nearest && s.opponent_ball_gap_m <= limit) s.opponent_on_ball = nearest;
}

// An opponent has its centre within `within_m` of `ball` (the referee's stuck-between-robots
// distance). Teammates do not count: a ball at our robot beside a teammate is ours to play, and
// spinning it would take it off a teammate who is receiving or holding it.
bool crowded(const world::Belief& belief, Vec2 ball, double within_m) {
  for (const world::Opponent& o : belief.opponents)
    if ((o.pos_m - ball).norm() <= within_m) return true;
  return false;
}

// The ball's stillness (a reference point it stays near, kept from the last frame) and whether
// it is pinned at the robot. Needs the ball, distance and opponent sensors.
void pinned_sensors(const world::Belief& belief, const SkillConfig& config,
                    const BallSensors* previous, BallSensors& s) {
  const bool still = previous != nullptr && previous->ball_still_since &&
                     (s.ball_m - previous->ball_still_ref_m).norm() <= config.ball_still_m;
  s.ball_still_ref_m = still ? previous->ball_still_ref_m : s.ball_m;
  s.ball_still_since = still ? previous->ball_still_since : belief.time;
  s.ball_still_s = belief.seconds_since(*s.ball_still_since);
  s.ball_at_wall = s.ball_distance_from_wall_m <= belief.ball_radius_m + config.pinned_wall_gap_m;
  const double surface_gap = s.ball_dist_m - belief.robot_radius_m - belief.ball_radius_m;
  const bool at_us = s.ball_on_front || surface_gap <= config.spin_near_ball_m;
  s.ball_pinned = at_us &&
                  (s.ball_at_wall || s.opponent_on_ball.has_value() ||
                   crowded(belief, s.ball_m, config.pinned_crowd_m)) &&
                  s.ball_still_s >= config.pinned_s;
}

}  // namespace

BallSensors compute_ball_sensors(const world::Belief& belief, const world::OwnRobot& robot,
                                 Machine machine, const SkillParams& params,
                                 const SkillConfig& config, const BallSensors* previous,
                                 std::optional<sim::wire::Time> last_kick) {
  BallSensors s;
  s.robot_distance_from_wall_m = distance_from_wall(belief.field, robot.pos_m);

  // Whether the robot moves at all, for "stuck" (Table 4's robot_s_tuck).
  const bool slow = robot.vel_mps.norm() < config.stuck_speed_mps &&
                    std::abs(robot.omega_radps) < config.stuck_omega_radps;
  if (slow) {
    s.slow_since = previous != nullptr && previous->slow_since ? previous->slow_since : belief.time;
    s.robot_stuck = belief.seconds_since(*s.slow_since) >= config.stuck_s;
  }

  s.kicker_ready = !last_kick || belief.seconds_since(*last_kick) >= config.kick_recharge_s;
  const world::GameState& game = belief.game;
  s.kicking_allowed = game.run == world::RunState::kRunning ||
                      (game.run == world::RunState::kRestartReady && game.restart_ours);

  const world::BallView& ball = belief.ball;
  s.ball_valid = ball.valid;
  if (!ball.valid) return s;
  s.ball_m = ball.pos_m;
  s.ball_vel_mps = ball.vel_mps;
  s.ball_speed_mps = ball.vel_mps.norm();
  s.ball_local_m = to_robot_frame(robot, ball.pos_m);
  s.ball_dist_m = (ball.pos_m - robot.pos_m).norm();
  s.ball_front_gap_m = s.ball_local_m.x - belief.ball_radius_m - config.front_distance_m;
  s.ball_held = ball.on_dribbler_of && ball.on_dribbler_of->side == tracking::Side::kOwn &&
                ball.on_dribbler_of->id == robot.id;
  s.ball_is_visible =
      !s.ball_held && !ball.on_dribbler_of && ball.age_s <= config.ball_visible_age_s;
  s.ball_lost = !s.ball_is_visible && !s.ball_held && ball.age_s > config.ball_lost_s;

  // On the front: the ball's centre ahead of the front plane (its surface may appear to overlap
  // the plate by up to a radius under noise), within the gap, and across the front's width.
  const bool was_on = previous != nullptr && previous->ball_on_front;
  const double gap_limit = was_on ? config.on_front_exit_gap_m : config.on_front_enter_gap_m;
  const bool geometric =
      s.ball_front_gap_m >= -belief.ball_radius_m && s.ball_front_gap_m <= gap_limit &&
      std::abs(s.ball_local_m.y) <= config.front_half_width_m + config.on_front_side_margin_m;
  s.ball_on_front = s.ball_held || geometric;
  s.ball_on_dribbler =
      s.ball_held ||
      (geometric && s.ball_front_gap_m <= config.dribbler_reach_m + config.on_dribbler_noise_m);
  s.can_kick = s.ball_on_front && s.kicker_ready && s.kicking_allowed;

  s.ball_distance_from_wall_m = distance_from_wall(belief.field, ball.pos_m);
  opponent_sensors(belief, config, previous, s);
  pinned_sensors(belief, config, previous, s);

  // The kicked ball leaves with the kick along the heading plus the robot's own velocity.
  s.aim_target_m = aim_target(machine, params, belief, config);
  if (s.aim_target_m && (*s.aim_target_m - ball.pos_m).norm() > 1e-6) {
    const double kick = std::min(params.kick_speed_mps, config.kick_speed_max_mps);
    const Vec2 kicked = unit_vector(robot.theta_rad) * kick + robot.vel_mps;
    s.aim_error_rad =
        sim::wire::wrap_angle(heading_of(*s.aim_target_m - ball.pos_m) - heading_of(kicked));
    s.shot_is_good = shooting_machine(machine, params) &&
                     std::abs(s.aim_error_rad) <= shot_tolerance(machine, params, config);
  }
  return s;
}

}  // namespace stp::skills

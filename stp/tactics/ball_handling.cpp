// What the active tactics share; see ball_handling.h.
#include "stp/tactics/ball_handling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/wire/angle.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

bool may_touch_ball(const world::GameState& game) {
  using world::Restart;
  using world::RunState;
  switch (game.run) {
    case RunState::kHalted:
    case RunState::kRunning:
      return true;
    case RunState::kStopped:
      return false;
    case RunState::kRestartSetup:
      return game.restart_ours && (game.restart == Restart::kDirectFreeKick ||
                                   game.restart == Restart::kIndirectFreeKick);
    case RunState::kRestartReady:
      return game.restart_ours;
  }
  return false;
}

double heading_of(Vec2 v) {
  if (v.squared_norm() <= 0.0) return 0.0;
  return std::atan2(v.y, v.x);
}

Vec2 behind_ball(Vec2 ball, Vec2 aim, double back_m) {
  const Vec2 d = ball - aim;
  const double len = d.norm();
  const Vec2 back = len > 1e-9 ? d / len : Vec2{-1.0, 0.0};
  return ball + back * back_m;
}

double aim_tolerance(double width_rad, const BallHandlingConfig& config) {
  return std::max(config.min_aim_tolerance_rad, width_rad / 2 - config.aim_margin_rad);
}

skills::SkillRequest wait_off_ball(const world::Belief& belief, Vec2 aim,
                                   const BallHandlingConfig& config) {
  const PlacementRules& rules = config.placement;
  const Vec2 ball = belief.ball.pos_m;
  const double keep = rules.stop_keep_out_m + belief.robot_radius_m + rules.keep_out_margin_m;
  const Vec2 target =
      legal_position(belief, behind_ball(ball, aim, keep), Placement::kFieldPlayer, rules);
  skills::SkillRequest r =
      position_request(belief, target, std::nullopt, Placement::kFieldPlayer, rules);
  // Our own kickoff or penalty being set up keeps the waiting shooter out too (position.h
  // applies the circle only for stops and their restarts).
  r.params.ball_keep_out_m = rules.stop_keep_out_m;
  r.params.avoid_ball = true;
  r.params.avoid_their_defense_area = true;
  return r;
}

bool ball_at_robot(const world::Belief& belief, const world::OwnRobot& robot,
                   const BallHandlingConfig& config) {
  const world::BallView& ball = belief.ball;
  if (!ball.valid) return false;
  if (ball.on_dribbler_of && ball.on_dribbler_of->side == tracking::Side::kOwn &&
      ball.on_dribbler_of->id == robot.id) {
    return true;
  }
  return (ball.pos_m - robot.pos_m).norm() <= config.at_ball_m &&
         (ball.vel_mps - robot.vel_mps).norm() <= config.at_ball_rel_speed_mps;
}

std::vector<eval::Circle> kick_obstacles(const world::Belief& belief, int own_id,
                                         std::optional<int> other_own_id) {
  ObstacleFilter filter;
  filter.skip_own_id = own_id;
  filter.skip_own_id2 = other_own_id;
  return robot_circles(belief, filter, belief.ball_radius_m);
}

double time_to_approach(const world::Belief& belief, int robot_id, Vec2 aim,
                        const BallHandlingConfig& config) {
  if (!belief.ball.valid) return kUnreachable_s;
  return time_to_reach(belief, robot_id, behind_ball(belief.ball.pos_m, aim, config.approach_m));
}

bool restart_ready(const world::GameState& game) {
  return game.run == world::RunState::kRunning ||
         (game.restart_pending() && game.restart_ours && may_touch_ball(game));
}

namespace {

// Out of the defense area at x = sign * length/2 grown by `grow` toward the field and to the
// sides, to its nearest front or side edge (the wall clamp keeps p in front of the goal line).
Vec2 out_of_defense_area(const sim::wire::FieldGeometry& field, int sign, double grow, Vec2 p) {
  const double front = sign * (field.half_length() - field.defense_area_depth_m - grow);
  const double half_w = field.defense_area_width_m / 2 + grow;
  const bool inside_x = sign > 0 ? p.x > front : p.x < front;
  if (!inside_x || std::abs(p.y) >= half_w) return p;
  if (std::abs(p.x - front) <= half_w - std::abs(p.y)) return {front, p.y};
  return {p.x, p.y >= 0.0 ? half_w : -half_w};
}

}  // namespace

KickerPose kicker_pose(const world::Belief& belief, Vec2 ball, Vec2 aim, double back_m,
                       const PlacementRules& rules) {
  KickerPose pose;
  pose.theta_rad = heading_of(aim - ball);
  Vec2 p = behind_ball(ball, aim, back_m);
  if (ball_keep_out_applies(belief, Placement::kFieldPlayer)) {
    pose.pos_m = legal_position(belief, p, Placement::kFieldPlayer, rules);
    return pose;
  }
  const double r = belief.robot_radius_m;
  const double x = belief.field.half_length() - r - rules.wall_margin_m;
  const double y = belief.field.half_width() - r - rules.wall_margin_m;
  p.x = std::clamp(p.x, -x, x);
  p.y = std::clamp(p.y, -y, y);
  p = out_of_defense_area(belief.field, +1, r + rules.defense_margin_m, p);
  p = out_of_defense_area(belief.field, -1, r + rules.defense_margin_m, p);
  pose.pos_m = p;
  return pose;
}

skills::SkillRequest kicker_request(const world::Belief& belief, const KickerPose& pose,
                                    const PlacementRules& rules) {
  skills::SkillRequest r =
      position_request(belief, pose.pos_m, pose.theta_rad, Placement::kFieldPlayer, rules);
  r.params.avoid_ball = true;
  r.params.ball_keep_out_m =
      ball_keep_out_applies(belief, Placement::kFieldPlayer) ? rules.stop_keep_out_m : 0.0;
  r.params.avoid_their_defense_area = true;
  r.params.avoid_our_defense_area = true;
  return r;
}

bool at_pose(const world::OwnRobot& robot, const KickerPose& pose, double tolerance_m,
             double tolerance_rad) {
  return (robot.pos_m - pose.pos_m).norm() <= tolerance_m &&
         std::abs(sim::wire::wrap_angle(robot.theta_rad - pose.theta_rad)) <= tolerance_rad;
}

bool our_restart(const world::GameState& game) {
  return game.restart_pending() && game.restart_ours;
}

Vec2 kick_course(const world::Belief& belief, Vec2 ball, Vec2 dir,
                 const RestartKickConfig& config) {
  const sim::wire::FieldGeometry& f = belief.field;
  const double r = belief.ball_radius_m;
  // Distance along dir to each wall the ball's edge would meet (infinite when moving away).
  const auto reach = [&](double p, double d, double half) {
    if (std::abs(d) < 1e-9) return std::numeric_limits<double>::infinity();
    return ((d > 0 ? half : -half) - (d > 0 ? r : -r) - p) / d;
  };
  const double tx = reach(ball.x, dir.x, f.half_length());
  const double ty = reach(ball.y, dir.y, f.half_width());
  if (std::min(tx, ty) > config.bank_m) return dir;
  if (tx < ty) {
    // The end wall, unless the ball meets it inside the goal mouth: then it is a shot.
    const double y_at = ball.y + dir.y * tx;
    if (std::abs(y_at) < f.goal_width_m / 2 - r) return dir;
    return {-dir.x, dir.y};
  }
  return {dir.x, -dir.y};
}

namespace {

bool inside_walls(const sim::wire::FieldGeometry& f, Vec2 p, double inset) {
  return std::abs(p.x) <= f.half_length() - inset && std::abs(p.y) <= f.half_width() - inset;
}

// Inside the defense area at x = sign * length/2 grown by `grow` toward the field and to the
// sides.
bool in_grown_defense_area(const sim::wire::FieldGeometry& f, int sign, double grow, Vec2 p) {
  const double depth = f.half_length() - sign * p.x;
  return depth <= f.defense_area_depth_m + grow &&
         std::abs(p.y) <= f.defense_area_width_m / 2 + grow;
}

double angle_between(Vec2 a, Vec2 b) {
  return std::abs(sim::wire::wrap_angle(heading_of(a) - heading_of(b)));
}

}  // namespace

bool kick_approach_clear(const world::Belief& belief, int robot_id, Vec2 ball, Vec2 dir,
                         double back_m, const BallHandlingConfig& config, bool robots) {
  const sim::wire::FieldGeometry& f = belief.field;
  const PlacementRules& rules = config.placement;
  const double r = belief.robot_radius_m;
  // The robot's centre when the kicker fires: GotoBall aims touch_push_m (0.015 m) into the
  // ball and Kick closes kick_push_m (0.02 m) more (skill_config.h), from the touch at 0.0965 m.
  const double touch = kFrontDistance_m + belief.ball_radius_m - 0.02;
  const double pose = std::max(back_m, touch);
  const double stage = std::max(config.restart.stage_m, pose);
  const double noise = config.restart.noise_margin_m;
  // The touch point needs room for the body (out of the defense areas: the laws); where the
  // robot stands and lines up, the margins the navigator and the placement rules keep.
  const struct {
    double back;
    double wall_inset;
    double defense_grow;
  } points[] = {
      {touch, r + 0.005, r},
      {(touch + pose) / 2, r + 0.005, r},
      {pose, r + rules.wall_margin_m + noise, r + rules.defense_margin_m},
      {stage, r + rules.wall_margin_m + noise, r + rules.defense_margin_m},
  };
  const double clear = 2 * r + config.restart.robot_clearance_m;
  for (const auto& pt : points) {
    const Vec2 p = ball - dir * pt.back;
    if (!inside_walls(f, p, pt.wall_inset)) return false;
    if (in_grown_defense_area(f, +1, pt.defense_grow, p) ||
        in_grown_defense_area(f, -1, pt.defense_grow, p))
      return false;
    if (!robots) continue;
    for (const world::OwnRobot& o : belief.own) {
      if (o.id != robot_id && (o.pos_m - p).norm() < clear) return false;
    }
    for (const world::Opponent& o : belief.opponents) {
      if ((o.pos_m - p).norm() < clear) return false;
    }
  }
  return true;
}

bool crosses_our_defense_area(const world::Belief& belief, Vec2 ball, Vec2 dir,
                              const RestartKickConfig& config, double length_m) {
  const sim::wire::FieldGeometry& f = belief.field;
  const Vec2 course = kick_course(belief, ball, dir, config);
  const double r = belief.ball_radius_m;
  Vec2 p = ball;
  Vec2 d = dir;
  for (double s = 0.0; s < length_m; s += 0.02) {
    p = p + d * 0.02;
    if (std::abs(p.x) > f.half_length() - r || std::abs(p.y) > f.half_width() - r) d = course;
    if (in_grown_defense_area(f, -1, r, p)) return true;
  }
  return false;
}

std::optional<RestartKick> restart_kick(const world::Belief& belief, int robot_id, Vec2 ball,
                                        Vec2 want, double back_m,
                                        const BallHandlingConfig& config) {
  const RestartKickConfig& rk = config.restart;
  if (want.squared_norm() <= 0.0) want = {1.0, 0.0};
  want = want / want.norm();
  // Robots move (teammates step aside, opponents must keep 500 mm): when they shut every
  // direction, the kick the walls and defense areas leave is still the one to wait for.
  for (const bool robots : {true, false}) {
    if (kick_approach_clear(belief, robot_id, ball, want, back_m, config, robots)) {
      return RestartKick{want, want, 0.0};
    }
    const double base = heading_of(want);
    const int steps =
        static_cast<int>(std::ceil(std::numbers::pi / std::max(rk.search_step_rad, 1e-3)));
    std::optional<RestartKick> best;
    double best_turn = 0.0;
    for (int i = 1; i <= steps; ++i) {
      for (const int side : {+1, -1}) {
        const double turn = std::min(i * rk.search_step_rad, std::numbers::pi);
        const double a = base + side * turn;
        const Vec2 dir{std::cos(a), std::sin(a)};
        if (!kick_approach_clear(belief, robot_id, ball, dir, back_m, config, robots)) continue;
        const Vec2 course = kick_course(belief, ball, dir, rk);
        // Never across the front of our own goal: better no kick (the referee forces play on).
        if (crosses_our_defense_area(belief, ball, dir, rk, rk.own_area_check_m)) continue;
        const double off = angle_between(course, want);
        if (!best || off < best->off_rad - 1e-9 ||
            (std::abs(off - best->off_rad) <= 1e-9 && turn < best_turn)) {
          best = RestartKick{dir, course, off};
          best_turn = turn;
        }
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

bool KickWatch::update(const world::Belief& belief, const world::OwnRobot& robot, Vec2 target_m,
                       double tolerance_rad) {
  if (kicked_ || !belief.ball.valid) return kicked_;
  const world::BallView& ball = belief.ball;
  const Vec2 from_robot = ball.pos_m - robot.pos_m;
  const bool on_dribbler = ball.on_dribbler_of &&
                           ball.on_dribbler_of->side == tracking::Side::kOwn &&
                           ball.on_dribbler_of->id == robot.id;
  if (on_dribbler || from_robot.norm() <= config_.near_m) {
    frames_since_near_ = 0;
    return false;  // still at the robot: not yet kicked
  }
  if (!frames_since_near_) return false;
  ++*frames_since_near_;
  const int memory_frames =
      std::max(1, static_cast<int>(std::ceil(config_.memory_s / std::max(belief.dt_s, 1e-3))));
  if (*frames_since_near_ > memory_frames) {
    frames_since_near_.reset();
    return false;
  }
  const double speed = ball.vel_mps.norm();
  if (speed < config_.min_speed_mps || ball.vel_mps.dot(from_robot) <= 0.0) return false;
  const Vec2 to_target = target_m - ball.pos_m;
  if (to_target.squared_norm() <= 0.0) return false;
  const double off =
      std::abs(sim::wire::wrap_angle(heading_of(ball.vel_mps) - heading_of(to_target)));
  kicked_ = off <= tolerance_rad + config_.heading_slack_rad;
  return kicked_;
}

Carry carry_ball(const world::Belief& belief, int robot_id, Vec2 to, const CarryRequest& carry,
                 const BallHandlingConfig& config) {
  Carry c;
  TacticOutput& out = c.output;
  const world::OwnRobot* me = belief.robot(robot_id);
  if (me == nullptr || !belief.ball.valid) {
    out.debug.note = "no ball";
    return c;
  }
  if (carry.to_is_aim) {
    out.debug.aim_m = to;
  } else {
    out.debug.target_m = to;
  }
  if (!may_touch_ball(belief.game)) {
    out.request = wait_off_ball(belief, to, config);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return c;
  }
  out.request.machine = carry.machine;
  skills::SkillParams& p = out.request.params;
  p.tactic = carry.tactic;
  p.target_m = to;
  p.theta_rad = carry.theta_rad;
  p.kick = skills::KickMode::kNoKick;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  if (carry.to_is_aim) out.debug.target_m = belief.ball.pos_m;
  out.debug.note = carry.note;
  c.robot = me;
  return c;
}

}  // namespace stp::tactics

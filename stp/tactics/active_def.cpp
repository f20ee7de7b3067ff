// The active_def tactic; see active_def.h.
#include "stp/tactics/active_def.h"

#include <algorithm>
#include <cmath>

#include "stp/tactics/position.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

std::optional<Intercept> intercept_point(const world::Belief& b, int robot_id,
                                         const ActiveDefConfig& config) {
  if (!b.ball.valid || b.robot(robot_id) == nullptr) return std::nullopt;
  const double speed = b.ball.vel_mps.norm();
  if (speed <= 1e-6) return std::nullopt;
  const Vec2 u = b.ball.vel_mps / speed;
  const double touch = kFrontDistance_m + b.ball_radius_m;
  const double max_kick = config.clear.handling.max_kick_mps;
  const double x_in = b.field.half_length() - b.ball_radius_m;
  const double y_in = b.field.half_width() - b.ball_radius_m;
  const double step = std::max(config.intercept_step_s, 1e-3);
  double last_d = -1.0;
  for (double t = step; t <= config.intercept_horizon_s + 1e-9; t += step) {
    const double d = ball_travel_m(speed, t, max_kick, config.ball);
    const Vec2 p = b.ball.pos_m + u * d;
    if (std::abs(p.x) > x_in || std::abs(p.y) > y_in) break;  // the wall turns it: unknown
    const Vec2 stand = p + u * touch;
    const bool stopped = d - last_d < 1e-6;
    last_d = d;
    if (is_legal_position(b, stand, Placement::kFieldPlayer, config.clear.handling.placement) &&
        time_to_reach(b, robot_id, stand) + config.intercept_margin_s <= t) {
      return Intercept{p, stand, t};
    }
    if (stopped) break;  // it lies still: GotoBall's business
  }
  return std::nullopt;
}

Vec2 guard_point(const world::Belief& b, const ActiveDefConfig& config) {
  const Vec2 ball = b.ball.pos_m;
  const Vec2 to_goal = b.our_goal() - ball;
  const double len = to_goal.norm();
  const Vec2 u = len > 1e-9 ? to_goal / len : Vec2{-1.0, 0.0};
  const Vec2 p = ball + u * std::min(config.guard_m, std::max(0.0, len));
  return legal_position(b, p, Placement::kFieldPlayer, config.clear.handling.placement);
}

ActiveDef::ActiveDef(std::optional<Coordinate> target, ActiveDefConfig config)
    : target_(target), config_(config), watch_(config.clear.kick_watch) {}

Vec2 ActiveDef::clear_target(const world::Belief& b, const world::OwnRobot& me, double& tolerance) {
  tolerance = config_.coordinate_tolerance_rad;
  if (target_) return target_->resolve(b);
  if (const auto aim = clear_aim(b, me.id, config_.clear, last_aim_)) {
    tolerance = aim_tolerance(aim->width_rad, config_.clear.handling);
    last_aim_ = aim->target_m;
    return aim->target_m;
  }
  last_aim_.reset();
  return b.their_goal();
}

std::optional<int> ActiveDef::update_holder(const world::Belief& b) {
  const world::BallProximity& p = b.proximity;
  const double ours = p.closest_own_id ? p.closest_own_m : 1e9;
  if (holder_) {
    const world::Opponent* o = b.opponent(*holder_);
    const double d = o != nullptr ? (o->pos_m - b.ball.pos_m).norm() : 1e9;
    if (d > config_.holder_leave_m || ours < d) holder_.reset();
  }
  if (!holder_ && p.closest_opponent_track && p.closest_opponent_m <= config_.holder_enter_m &&
      p.closest_opponent_m + config_.holder_lead_m <= ours) {
    holder_ = p.closest_opponent_track;
  }
  return holder_;
}

bool ActiveDef::goal_side(const world::Belief& b, const world::OwnRobot& me, bool was) const {
  const Vec2 ball = b.ball.pos_m;
  const Vec2 to_goal = b.our_goal() - ball;
  const double len = to_goal.norm();
  if (len <= 1e-9) return false;
  const Vec2 u = to_goal / len;
  const Vec2 r = me.pos_m - ball;
  const double along = r.dot(u);
  const double lateral = std::abs(u.cross(r));
  const double limit = was ? config_.goal_side_leave_m : config_.goal_side_enter_m;
  return along > (was ? 0.0 : b.robot_radius_m) && lateral <= limit;
}

void ActiveDef::move_ball(Vec2 to, double tolerance, TacticOutput& out) const {
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kClear;
  p.target_m = to;
  p.kick = skills::KickMode::kKickIfWeCan;
  p.kick_speed_mps = config_.clear.handling.max_kick_mps;
  p.aim_tolerance_rad = tolerance;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
}

TacticOutput ActiveDef::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const BallHandlingConfig& handling = config_.clear.handling;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  double tolerance = 0.0;
  const Vec2 to = clear_target(b, *me, tolerance);
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    mode_ = Mode::kClear;
    out.request = wait_off_ball(b, to, handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }

  // The decisions, each with its own hysteresis.
  const double speed = b.ball.vel_mps.norm();
  moving_ = speed > (moving_ ? config_.move_leave_mps : config_.move_enter_mps);
  const std::optional<int> holder = update_holder(b);
  const bool near = (b.ball.pos_m - me->pos_m).norm() <= config_.near_ball_m;
  std::optional<Intercept> meet;
  if (holder) {
    // Near the holder a challenge now beats walking around it: the StealBall skill comes in
    // from the side anyway. From farther the robot first gets goal-side.
    const bool was = mode_ == Mode::kChallenge;
    const double reach = config_.challenge_m + (was ? config_.challenge_slack_m : 0.0);
    const bool close = (b.ball.pos_m - me->pos_m).norm() <= reach;
    mode_ = close || goal_side(b, *me, was) ? Mode::kChallenge : Mode::kGuard;
  } else if (moving_ && !near && (meet = intercept_point(b, me->id, config_))) {
    mode_ = Mode::kIntercept;
  } else {
    mode_ = Mode::kClear;
  }

  const PlacementRules& rules = handling.placement;
  switch (mode_) {
    case Mode::kIntercept:
      out.request = position_request(b, meet->robot_m, heading_of(b.ball.pos_m - meet->robot_m),
                                     Placement::kFieldPlayer, rules);
      out.request.params.avoid_ball = false;
      out.debug.target_m = meet->robot_m;
      out.debug.note = "intercept";
      break;
    case Mode::kGuard: {
      const Vec2 g = guard_point(b, config_);
      out.request = position_request(b, g, std::nullopt, Placement::kFieldPlayer, rules);
      out.request.params.face_ball = true;
      out.request.params.avoid_ball = true;
      out.debug.target_m = g;
      out.debug.note = "guard";
      break;
    }
    case Mode::kChallenge:
      move_ball(to, tolerance, out);
      out.debug.target_m = b.ball.pos_m;
      out.debug.note = "challenge";
      break;
    case Mode::kClear:
      move_ball(to, tolerance, out);
      out.debug.target_m = behind_ball(b.ball.pos_m, to, handling.approach_m);
      out.debug.note = "active defense";
      break;
  }
  if (watch_.update(b, *me, to, tolerance)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "cleared";
  }
  return out;
}

double ActiveDef::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  if (!b.ball.valid) return kUnreachable_s;
  const world::BallProximity& p = b.proximity;
  if (p.closest_opponent_track && p.closest_opponent_m <= config_.holder_enter_m) {
    return time_to_reach(b, ctx.robot_id, guard_point(b, config_));
  }
  if (b.ball.vel_mps.norm() > config_.move_enter_mps) {
    if (const auto meet = intercept_point(b, ctx.robot_id, config_)) return meet->t_s;
  }
  const Vec2 aim = target_ ? target_->resolve(b) : (last_aim_ ? *last_aim_ : b.their_goal());
  return time_to_approach(b, ctx.robot_id, aim, config_.clear.handling);
}

TacticDeclaration ActiveDef::declaration() {
  return {.name = "active_def",
          .kinds = {ParamKind::kCoordinate},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            return std::make_unique<ActiveDef>(a.get<Coordinate>(0));
          }};
}

}  // namespace stp::tactics

// The pass tactic and the two-phase ball model of its kick speed; see pass.h.
#include "stp/tactics/pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/wire/angle.h"
#include "stp/eval/deflection.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

double ball_speed_after(double kick_mps, double distance_m, const BallModel& model) {
  if (kick_mps <= 0.0) return 0.0;
  const double d = std::max(0.0, distance_m);
  const double v_roll = model.roll_ratio * kick_mps;
  const double slide_m = (kick_mps * kick_mps - v_roll * v_roll) / (2 * model.slide_decel_mps2);
  if (d <= slide_m) return std::sqrt(kick_mps * kick_mps - 2 * model.slide_decel_mps2 * d);
  const double v2 = v_roll * v_roll - 2 * model.roll_decel_mps2 * (d - slide_m);
  return v2 > 0.0 ? std::sqrt(v2) : 0.0;
}

double ball_travel_m(double speed_mps, double t_s, double max_kick_mps, const BallModel& model) {
  double v = std::max(0.0, speed_mps);
  double t = std::max(0.0, t_s);
  double d = 0.0;
  const double v_roll = model.roll_ratio * max_kick_mps;
  if (v > v_roll) {
    const double slide_t = std::min(t, (v - v_roll) / model.slide_decel_mps2);
    d += v * slide_t - 0.5 * model.slide_decel_mps2 * slide_t * slide_t;
    v -= model.slide_decel_mps2 * slide_t;
    t -= slide_t;
  }
  const double roll_t = std::min(t, v / model.roll_decel_mps2);
  return d + v * roll_t - 0.5 * model.roll_decel_mps2 * roll_t * roll_t;
}

double kick_speed_for_arrival(double distance_m, double arrival_mps, double max_kick_mps,
                              const BallModel& model) {
  const double d = std::max(0.0, distance_m);
  const double va = std::max(0.0, arrival_mps);
  const double k2 = model.roll_ratio * model.roll_ratio;
  // Arrival while rolling: the slide covers (1 - k^2) v0^2 / (2 a_s), the roll the rest.
  const double rolling =
      std::sqrt((va * va + 2 * model.roll_decel_mps2 * d) /
                (k2 + (1 - k2) * model.roll_decel_mps2 / model.slide_decel_mps2));
  const double v0 = va <= model.roll_ratio * rolling
                        ? rolling
                        : std::sqrt(va * va + 2 * model.slide_decel_mps2 * d);  // still sliding
  return std::min(v0, max_kick_mps);
}

Pass::Pass(RoleRef receiver, PassConfig config)
    : receiver_(receiver), config_(config), watch_(config.kick_watch) {}

TacticOutput Pass::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput Pass::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 ball = b.ball.pos_m;
  const std::optional<int> receiver_id = ctx.roles.robot_of_role(receiver_.role);
  const world::OwnRobot* receiver = receiver_id ? b.robot(*receiver_id) : nullptr;
  if (receiver != nullptr && receiver->id == me->id) receiver = nullptr;
  if (our_restart(b.game) && may_touch_ball(b.game)) return run_restart(ctx, *me, receiver);
  restart_mode_ = RestartMode::kUndecided;
  if (receiver == nullptr) {
    const Vec2 t = legal_position(b, behind_ball(ball, b.their_goal(), config_.handling.approach_m),
                                  Placement::kFieldPlayer, config_.handling.placement);
    out.request =
        position_request(b, t, std::nullopt, Placement::kFieldPlayer, config_.handling.placement);
    out.request.params.avoid_ball = true;
    out.debug.target_m = t;
    out.debug.note = "no receiver";
    return out;
  }
  const Vec2 to = receiver->pos_m;
  out.debug.aim_m = to;
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, to, config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.note = "wait for restart";
    return out;
  }

  const std::optional<eval::AimResult> aim = pass_aim(b, *me, *receiver);
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kPass;
  if (!aim) {
    lane_open_since_.reset();
    committed_ = false;
  } else if (!committed_) {
    if (!lane_open_since_) lane_open_since_ = b.time;
    const bool settled = receiver->vel_mps.norm() <= config_.ready_speed_mps;
    if (settled || b.seconds_since(*lane_open_since_) + 1e-9 >= config_.max_wait_s) {
      committed_ = true;
    }
  }
  if (!aim || !committed_) {
    // Keep the ball where it is, turned toward the receiver, until a lane opens and the
    // receiver is ready for it.
    last_aim_.reset();
    out.request.machine = skills::Machine::kDribbleToPoint;
    p.target_m = ball;
    p.theta_rad = heading_of(to - ball);
    p.kick = skills::KickMode::kNoKick;
    out.debug.note = aim ? "wait for receiver" : "lane blocked";
  } else {
    last_aim_ = aim->target_m;
    last_tolerance_rad_ = aim_tolerance(aim->width_rad, config_.handling);
    kick_request(aim->target_m, pass_speed(b, aim->target_m), last_tolerance_rad_, out);
    out.debug.note = "pass";
  }
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.target_m = behind_ball(ball, p.target_m, config_.handling.approach_m);
  // The ball heading for the receiver (its centre; the lane's half-width as the tolerance).
  if (watch_.update(b, *me, to, last_tolerance_rad_)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "passed";
  }
  return out;
}

std::optional<eval::AimResult> Pass::pass_aim(const world::Belief& b, const world::OwnRobot& me,
                                              const world::OwnRobot& receiver) const {
  const std::vector<eval::Circle> obstacles = kick_obstacles(b, me.id, receiver.id);
  const eval::Segment reception =
      eval::reception_segment(b.ball.pos_m, receiver.pos_m, b.robot_radius_m);
  return eval::aim(b.ball.pos_m, reception, obstacles, config_.aim, last_aim_);
}

double Pass::pass_speed(const world::Belief& b, Vec2 target) const {
  const double travel = (target - b.ball.pos_m).norm() - kFrontDistance_m - b.ball_radius_m;
  return kick_speed_for_arrival(travel, config_.arrival_speed_mps, config_.handling.max_kick_mps,
                                config_.ball);
}

void Pass::kick_request(Vec2 target, double speed_mps, double tolerance_rad,
                        TacticOutput& out) const {
  out.request.machine = skills::Machine::kMoveBall;
  skills::SkillParams& p = out.request.params;
  p.tactic = skills::TacticKind::kPass;
  p.target_m = target;
  p.kick = skills::KickMode::kKickIfWeCan;
  p.kick_speed_mps = speed_mps;
  p.aim_tolerance_rad = tolerance_rad;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  out.debug.aim_m = target;
}

std::optional<Vec2> Pass::kick_from_here(const world::Belief& b, const world::OwnRobot& me) const {
  const BallHandlingConfig& h = config_.handling;
  const Vec2 line = b.ball.pos_m - me.pos_m;
  const double dist = line.norm();
  if (dist <= 1e-9 || dist > h.restart.stage_m + 0.05) return std::nullopt;
  const Vec2 dir = line / dist;
  const double facing = std::abs(sim::wire::wrap_angle(me.theta_rad - heading_of(dir)));
  if (facing > h.restart.here_rad) return std::nullopt;
  if (!kick_approach_clear(b, me.id, b.ball.pos_m, dir, h.approach_m, h)) return std::nullopt;
  if (crosses_our_defense_area(b, b.ball.pos_m, dir, h.restart, h.restart.own_area_check_m))
    return std::nullopt;
  return dir;
}

TacticOutput Pass::run_restart(const TacticContext& ctx, const world::OwnRobot& me,
                               const world::OwnRobot* receiver) {
  const world::Belief& b = ctx.belief;
  const BallHandlingConfig& h = config_.handling;
  const RestartKickConfig& rk = h.restart;
  const Vec2 ball = b.ball.pos_m;
  TacticOutput out;
  // The wanted direction: the receiver, or their goal without one.
  const Vec2 want = (receiver != nullptr ? receiver->pos_m : b.their_goal()) - ball;

  if (restart_mode_ != RestartMode::kKick && receiver != nullptr) {
    // The pass, when its lane is open and the kicker can kick along it with its one touch;
    // once started it is kept (the receiver holds still for it), on last frame's aim if the
    // lane closes for a frame.
    const std::optional<eval::AimResult> aim = pass_aim(b, me, *receiver);
    if (aim) {
      const Vec2 dir = (aim->target_m - ball) / std::max((aim->target_m - ball).norm(), 1e-9);
      if (restart_mode_ == RestartMode::kPass ||
          kick_approach_clear(b, me.id, ball, dir, h.approach_m, h)) {
        restart_mode_ = RestartMode::kPass;
        last_aim_ = aim->target_m;
        last_tolerance_rad_ = aim_tolerance(aim->width_rad, h);
      }
    }
    if (restart_mode_ == RestartMode::kPass && last_aim_) {
      kick_request(*last_aim_, pass_speed(b, *last_aim_), last_tolerance_rad_, out);
      out.debug.target_m = behind_ball(ball, *last_aim_, h.approach_m);
      out.debug.note = "restart pass";
      if (watch_.update(b, me, receiver->pos_m, last_tolerance_rad_)) {
        out.status = TacticStatus::kSucceeded;
        out.debug.note = "passed";
      }
      return out;
    }
  }

  // A committed kick whose approach the belief now shows shut (a robot stepped in, the ball
  // estimate moved) is decided again.
  if (restart_mode_ == RestartMode::kKick) {
    const Vec2 d = restart_target_m_ - ball;
    if (d.norm() <= 1e-9 || !kick_approach_clear(b, me.id, ball, d / d.norm(), h.approach_m, h)) {
      restart_mode_ = RestartMode::kUndecided;
    }
  }
  if (restart_mode_ == RestartMode::kUndecided) {
    const std::optional<RestartKick> k = restart_kick(b, me.id, ball, want, h.approach_m, h);
    if (b.seconds_since(b.game.since) < rk.wait_s || !k) {
      // No pass yet: wait at the pose the kick would be taken from (never touching the ball).
      const Vec2 aim = k ? ball + k->dir : ball + want;
      const KickerPose pose = kicker_pose(b, ball, aim, h.approach_m, h.placement);
      out.request = kicker_request(b, pose, h.placement);
      out.debug.target_m = pose.pos_m;
      out.debug.aim_m = aim;
      out.debug.note = k ? "wait for lane" : "no kick open";
      return out;
    }
    // Waited long enough: shoot if the goal is open along a kickable line, else the open kick
    // whose course is nearest the receiver (a bank off the wall, often), fast enough to count.
    restart_mode_ = RestartMode::kKick;
    const eval::Segment goal = their_goal_mouth(b);
    const auto shot = eval::aim(ball, goal, kick_obstacles(b, me.id), config_.aim);
    const Vec2 shot_dir =
        shot ? (shot->target_m - ball) / std::max((shot->target_m - ball).norm(), 1e-9) : Vec2{};
    if (shot && kick_approach_clear(b, me.id, ball, shot_dir, h.approach_m, h)) {
      restart_target_m_ = shot->target_m;
      restart_speed_mps_ = h.max_kick_mps;
      restart_tolerance_rad_ = aim_tolerance(shot->width_rad, h);
      restart_note_ = "restart shot";
    } else if (const std::optional<Vec2> here = kick_from_here(b, me)) {
      // The kicker already lines up an open kick (position_for_kick chose it): take it.
      restart_target_m_ = ball + *here;
      restart_speed_mps_ = std::clamp(pass_speed(b, ball + want), rk.min_kick_mps, h.max_kick_mps);
      restart_tolerance_rad_ = std::max(h.min_aim_tolerance_rad, rk.search_step_rad / 2);
      restart_note_ = "restart kick";
    } else {
      restart_target_m_ = ball + k->dir;
      restart_speed_mps_ = std::clamp(pass_speed(b, ball + want), rk.min_kick_mps, h.max_kick_mps);
      restart_tolerance_rad_ = std::max(h.min_aim_tolerance_rad, rk.search_step_rad / 2);
      restart_note_ = "restart kick";
    }
  }
  kick_request(restart_target_m_, restart_speed_mps_, restart_tolerance_rad_, out);
  out.debug.target_m = behind_ball(ball, restart_target_m_, h.approach_m);
  out.debug.note = restart_note_;
  // Any direction counts as the kick: a bank turns the ball at once.
  if (watch_.update(b, me, restart_target_m_, std::numbers::pi)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "kicked";
  }
  return out;
}

double Pass::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  Vec2 aim = b.their_goal();
  if (last_aim_) {
    aim = *last_aim_;
  } else if (const std::optional<int> id = ctx.roles.robot_of_role(receiver_.role)) {
    if (const world::OwnRobot* r = b.robot(*id)) aim = r->pos_m;
  }
  return time_to_approach(b, ctx.robot_id, aim, config_.handling);
}

TacticDeclaration Pass::declaration() {
  return {.name = "pass",
          .kinds = {ParamKind::kRole},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto role = a.get<RoleRef>(0);
            if (!role) return nullptr;
            return std::make_unique<Pass>(*role);
          }};
}

}  // namespace stp::tactics

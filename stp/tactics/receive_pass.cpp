// The receive_pass tactic; see receive_pass.h.
#include "stp/tactics/receive_pass.h"

#include <cmath>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

// The ball's path as seen from a robot: its direction, how far ahead of the ball the robot's
// projection lies, and how far the robot is off the line.
struct PathView {
  Vec2 dir;
  double speed = 0.0;
  double along_m = 0.0;
  double lateral_m = 0.0;
};

std::optional<PathView> path_view(const world::BallView& ball, Vec2 robot) {
  const double speed = ball.vel_mps.norm();
  if (speed <= 1e-9) return std::nullopt;
  const Vec2 u = ball.vel_mps / speed;
  const Vec2 to_robot = robot - ball.pos_m;
  return PathView{u, speed, to_robot.dot(u), std::abs(u.cross(to_robot))};
}

}  // namespace

ReceivePass::ReceivePass(ReceiveConfig config) : config_(config) {}

TacticOutput ReceivePass::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput ReceivePass::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const PlacementRules& rules = config_.handling.placement;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr) {
    out.debug.note = "lost";
    return out;
  }
  if (!hold_m_) hold_m_ = me->pos_m;
  const auto hold = [&](const char* note) {
    const Vec2 t = legal_position(b, *hold_m_, Placement::kFieldPlayer, rules);
    out.request = position_request(b, t, std::nullopt, Placement::kFieldPlayer, rules);
    out.request.params.avoid_ball = true;
    out.debug.target_m = t;
    out.debug.note = note;
  };
  if (!b.ball.valid) {
    hold("no ball");
    return out;
  }
  if (!may_touch_ball(b.game)) {
    coming_ = false;
    hold("wait for restart");
    return out;
  }
  skills::SkillParams& p = out.request.params;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  if (ball_at_robot(b, *me, config_.handling)) {
    coming_ = false;
    out.request.machine = skills::Machine::kReceive;
    p.target_m = me->pos_m;
    p.face_ball = true;
    p.theta_rad = me->theta_rad;
    out.status = TacticStatus::kSucceeded;
    out.debug.target_m = me->pos_m;
    out.debug.note = "received";
    return out;
  }

  const std::optional<PathView> v = path_view(b.ball, me->pos_m);
  const bool coming_now = v && v->speed > config_.pass_speed_mps && v->along_m > 0.0 &&
                          v->lateral_m < config_.lane_half_width_m;
  const bool still_coming =
      coming_ && v && v->speed > config_.end_speed_mps && v->along_m > -config_.passed_m;
  coming_ = coming_now || still_coming;
  // The pass's direction is the one it came in with, not where a touch has sent it since.
  if (coming_now) pass_dir_ = v->dir;

  if (pass_dir_ && b.ball.vel_mps.norm() > config_.end_speed_mps &&
      (b.ball.pos_m - me->pos_m).dot(*pass_dir_) > config_.passed_m) {
    coming_ = false;
    hold("missed");
    out.status = TacticStatus::kFailed;
    return out;
  }
  if (coming_) {
    // Meet it where its line passes nearest: the robot's projection on the path. The front is
    // projected (the centre less the touch distance toward the ball), so a robot that has
    // stepped onto the line with its front there keeps the same point from frame to frame
    // instead of chasing its own projection along the path.
    const double touch = kFrontDistance_m + b.ball_radius_m;
    const double along = std::max(0.0, v->along_m - touch);
    const Vec2 meet =
        legal_position(b, b.ball.pos_m + v->dir * along, Placement::kFieldPlayer, rules);
    out.request.machine = skills::Machine::kReceive;
    p.target_m = meet;
    p.face_ball = true;
    p.theta_rad = heading_of(-v->dir);
    out.debug.target_m = meet;
    out.debug.note = "receive";
  } else if (pass_dir_) {
    // The pass was seen and has stopped short (or been knocked aside): go and take the ball.
    out.request.machine = skills::Machine::kMoveBall;
    p.kick = skills::KickMode::kNoKick;
    p.target_m = b.their_goal();
    out.debug.target_m = b.ball.pos_m;
    out.debug.note = "collect";
  } else {
    hold("wait for pass");
  }
  return out;
}

double ReceivePass::estimated_time_s(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  const world::OwnRobot* r = b.robot(ctx.robot_id);
  if (r == nullptr) return kUnreachable_s;
  if (b.ball.valid) {
    const std::optional<PathView> v = path_view(b.ball, r->pos_m);
    if (v && v->speed > config_.pass_speed_mps && v->along_m > 0.0) {
      return time_to_reach(b, ctx.robot_id, b.ball.pos_m + v->dir * v->along_m);
    }
  }
  return time_to_reach(b, ctx.robot_id, hold_m_ ? *hold_m_ : r->pos_m);
}

TacticDeclaration ReceivePass::declaration() {
  return {.name = "receive_pass",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = make_plain<ReceivePass>};
}

}  // namespace stp::tactics

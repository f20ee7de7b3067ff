// The shoot tactic, Table 3 of the paper; see shoot.h.
#include "stp/tactics/shoot.h"

#include <cmath>
#include <string>
#include <vector>

#include "sim/wire/angle.h"
#include "stp/tactics/tactic_geometry.h"
#include "stp/tactics/tactic_tuning.h"

namespace stp::tactics {

Shoot::Shoot(ShootMode mode, std::optional<RoleRef> deflect_to, ShootConfig config)
    : mode_(mode), deflect_to_(deflect_to), config_(config), watch_(config.kick_watch) {}

TacticOutput Shoot::run(const TacticContext& ctx) {
  TacticOutput out = decide(ctx);
  fail_on_loss(loss_, ctx.belief, out);
  return out;
}

TacticOutput Shoot::decide(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  TacticOutput out;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr || !b.ball.valid) {
    out.debug.note = "no ball";
    return out;
  }
  const Vec2 ball = b.ball.pos_m;
  const eval::Segment goal = their_goal_mouth(b);
  if (!may_touch_ball(b.game)) {
    out.request = wait_off_ball(b, goal.midpoint(), config_.handling);
    out.debug.target_m = out.request.params.target_m;
    out.debug.aim_m = goal.midpoint();
    out.debug.note = "wait for restart";
    return out;
  }

  using Kind = Choice::Kind;
  const auto was = [&](Kind k, int id = -1) {
    return last_ && last_->kind == k && (k != Kind::kTeammate || last_->teammate_id == id);
  };
  const std::vector<eval::Circle> obstacles = kick_obstacles(b, me->id);

  std::optional<Choice> best;  // Table 3's SParam and bestscore
  if (mode_ == ShootMode::kNoAim) {
    // Straight at the centre; the tolerance is the whole mouth seen from the ball.
    const double to_a = heading_of(goal.a - ball), to_b = heading_of(goal.b - ball);
    const double span = std::abs(sim::wire::wrap_angle(to_b - to_a));
    best = Choice{Kind::kGoal, -1, goal.midpoint(), aim_tolerance(span, config_.handling), 1.0};
  } else {
    // Lines 1-6: the goal.
    const std::optional<Vec2> previous_goal =
        was(Kind::kGoal) ? std::optional<Vec2>(last_->target_m) : std::nullopt;
    if (const auto a = eval::aim(ball, goal, obstacles, config_.aim, previous_goal)) {
      const double score = a->score + (was(Kind::kGoal) ? config_.hysteresis : 0.0);
      best = Choice{Kind::kGoal, -1, a->target_m, aim_tolerance(a->width_rad, config_.handling),
                    score};
    }
    // Lines 7-14: the teammates who could deflect it in.
    std::vector<const world::OwnRobot*> mates;
    if (mode_ == ShootMode::kAim) {
      for (const world::OwnRobot& r : b.own) {
        if (r.id != me->id && r.id != b.goalie_id) mates.push_back(&r);
      }
    } else if (deflect_to_) {
      const std::optional<int> id = ctx.roles.robot_of_role(deflect_to_->role);
      const world::OwnRobot* r = id ? b.robot(*id) : nullptr;
      if (r != nullptr && r->id != me->id) mates.push_back(r);
    }
    for (const world::OwnRobot* j : mates) {
      const std::vector<eval::Circle> others = kick_obstacles(b, me->id, j->id);
      const std::optional<Vec2> previous =
          was(Kind::kTeammate, j->id) ? std::optional<Vec2>(last_->target_m) : std::nullopt;
      const auto d = eval::deflection(ball, j->pos_m, goal, others, config_.deflection, previous);
      if (!d || d->score <= config_.threshold) continue;
      const double score = d->score + (was(Kind::kTeammate, j->id) ? config_.hysteresis : 0.0);
      if (!best || score > best->score) {
        best = Choice{Kind::kTeammate, j->id, d->aim_m,
                      aim_tolerance(2 * d->aim_half_width_rad, config_.handling), score};
      }
    }
  }

  skills::SkillParams& p = out.request.params;
  out.request.machine = skills::Machine::kMoveBall;
  p.tactic = skills::TacticKind::kShoot;
  p.avoid_our_defense_area = true;
  p.avoid_their_defense_area = true;
  if (!best || best->score < config_.threshold) {
    // Lines 15-17: no kick is good enough; dribble to where one will be.
    std::vector<Vec2> opponents;
    for (const world::Opponent& o : b.opponents) opponents.push_back(o.pos_m);
    const eval::DribbleScene scene{ball, goal, obstacles, opponents, b.field};
    const std::optional<Vec2> previous =
        was(Kind::kDribble) ? std::optional<Vec2>(last_->target_m) : std::nullopt;
    const auto t = eval::dribble_target(scene, eval::CircleRegion{{ball, config_.dribble_radius_m}},
                                        config_.dribble, ctx.decisions, previous);
    const Vec2 target = t ? t->target_m : goal.midpoint();
    last_ = Choice{Kind::kDribble, -1, target, 0.0, t ? t->value : 0.0};
    p.target_m = target;
    p.kick = skills::KickMode::kNoKick;
    out.debug.note = "dribble target";
  } else {
    last_ = best;
    last_kick_ = best;
    p.target_m = best->target_m;
    p.kick = skills::KickMode::kKickIfWeCan;
    p.aim_tolerance_rad = best->tolerance_rad;
    if (best->kind == Kind::kTeammate) {
      const double travel = (best->target_m - ball).norm() - kFrontDistance_m - b.ball_radius_m;
      p.kick_speed_mps = kick_speed_for_arrival(travel, config_.deflect_arrival_mps,
                                                config_.handling.max_kick_mps, config_.ball);
      out.debug.note = "aim teammate " + std::to_string(best->teammate_id);
    } else {
      p.kick_speed_mps = config_.handling.max_kick_mps;
      out.debug.note = mode_ == ShootMode::kNoAim ? "no aim" : "aim goal";
    }
  }
  out.debug.aim_m = p.target_m;
  out.debug.target_m = behind_ball(ball, p.target_m, config_.handling.approach_m);

  // Success: the ball left the robot toward what it last chose to kick at (a dribble is no kick).
  if (last_kick_ && watch_.update(b, *me, last_kick_->target_m, last_kick_->tolerance_rad)) {
    out.status = TacticStatus::kSucceeded;
    out.debug.note = "kicked";
  }
  return out;
}

double Shoot::estimated_time_s(const TacticContext& ctx) const {
  const Vec2 aim = last_ ? last_->target_m : ctx.belief.their_goal();
  return time_to_approach(ctx.belief, ctx.robot_id, aim, config_.handling);
}

TacticDeclaration Shoot::declaration() {
  return {.name = "shoot",
          .kinds = {ParamKind::kShootMode},
          .required = 0,
          .defaults = {Keyword{"aim"}},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const std::string mode = a.get<Keyword>(0).value_or(Keyword{"aim"}).word;
            const ShootConfig config = a.tuning() ? a.tuning()->shoot : ShootConfig{};
            if (mode == "noaim")
              return std::make_unique<Shoot>(ShootMode::kNoAim, std::nullopt, config);
            if (mode == "deflect")
              return std::make_unique<Shoot>(ShootMode::kDeflect, a.get<RoleRef>(1), config);
            return std::make_unique<Shoot>(ShootMode::kAim, std::nullopt, config);
          }};
}

}  // namespace stp::tactics

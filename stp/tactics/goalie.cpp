// The goalie tactic; see goalie.h.
#include "stp/tactics/goalie.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "stp/skills/skill_geometry.h"
#include "stp/tactics/tactic_geometry.h"
#include "stp/tactics/tactic_tuning.h"
#include "stp/world/defense_area.h"

namespace stp::tactics {

Goalie::Goalie(GoalieConfig config) : config_(config) {}

bool Goalie::wants_clear(const world::Belief& b) const {
  if (!b.ball.valid || b.game.run != world::RunState::kRunning) return false;
  const double speed = b.ball.vel_mps.norm();
  // Enter with the ball in the area grown by the enter margin; leave when it is out of the area
  // grown by the (larger) leave margin, or moving fast again.
  const auto near_area = [&](double m) {
    return world::in_defense_area(b.field, b.ball.pos_m, -1, m);
  };
  if (clearing_) return near_area(config_.clear_area_margin_m) && speed <= config_.clear_leave_mps;
  return near_area(config_.clear_enter_margin_m) && speed < config_.clear_enter_mps;
}

Vec2 Goalie::block_target(const world::Belief& b) const {
  const eval::Segment mouth = our_goal_mouth(b);
  eval::BallState ball = ball_state(b);
  // A ball on or behind the goal line (in the goal, rolling along it) is defended as if just
  // in front of it: otherwise the evaluation's "front" would flip into the goal.
  ball.pos_m.x = std::max(ball.pos_m.x, mouth.a.x + b.ball_radius_m);
  eval::LineDefenseConfig line = config_.line;
  line.robot_radius_m = b.robot_radius_m;
  line.ball_radius_m = b.ball_radius_m;
  const eval::LineDefense d = *eval::defend_line(mouth, config_.distance_m, ball, {}, line);
  Vec2 p = d.target_m;
  const double half_mouth = b.field.goal_width_m / 2;
  p.y = std::clamp(p.y, -half_mouth, half_mouth);
  p.x = std::clamp(p.x, mouth.a.x, mouth.a.x + b.field.defense_area_depth_m);
  return legal_position(b, p, Placement::kGoalie, config_.rules);
}

Vec2 Goalie::clear_aim(const world::Belief& b, int robot_id) const {
  const double half_w = b.field.half_width() - b.robot_radius_m;
  const eval::Segment halfway{{0.0, -half_w}, {0.0, half_w}};
  ObstacleFilter others;
  others.skip_own_id = robot_id;
  const std::vector<eval::Circle> obstacles = robot_circles(b, others, b.ball_radius_m);
  const std::optional<eval::AimResult> a =
      eval::aim(b.ball.pos_m, halfway, obstacles, config_.clear_aim, last_clear_aim_m_);
  // Everything shut: straight up the field, where the kick at least leaves the area.
  return a ? a->target_m : Vec2{0.0, b.ball.pos_m.y};
}

TacticOutput Goalie::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  clearing_ = wants_clear(b);
  TacticOutput out;
  skills::SkillParams& p = out.request.params;
  out.request.machine = skills::Machine::kGoalie;
  p.tactic = skills::TacticKind::kGoalie;
  p.avoid_our_defense_area = false;
  p.ball_keep_out_m =
      ball_keep_out_applies(b, Placement::kGoalie) ? config_.rules.stop_keep_out_m : 0.0;
  const Vec2 t = block_target(b);
  p.target_m = t;
  p.face_ball = true;
  p.theta_rad = heading_to_ball(b, t);
  out.debug.target_m = t;
  if (clearing_) {
    last_clear_aim_m_ = clear_aim(b, ctx.robot_id);
    p.kick = skills::KickMode::kKickAnywhere;
    out.debug.aim_m = last_clear_aim_m_;
    p.clear_to_m = last_clear_aim_m_;
    out.debug.note = "goalie clear";
  } else {
    last_clear_aim_m_.reset();
    p.kick = skills::KickMode::kNoKick;
    out.debug.note = "goalie block";
  }
  return out;
}

double Goalie::estimated_time_s(const TacticContext& ctx) const {
  const Vec2 t = wants_clear(ctx.belief) ? ctx.belief.ball.pos_m : block_target(ctx.belief);
  return time_to_reach(ctx.belief, ctx.robot_id, t);
}

TacticDeclaration Goalie::declaration() {
  return {.name = "goalie",
          .kinds = {},
          .required = 0,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            return std::make_unique<Goalie>(a.tuning() ? a.tuning()->goalie : GoalieConfig{});
          }};
}

}  // namespace stp::tactics

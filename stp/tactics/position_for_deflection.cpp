// The position_for_deflection tactic; see position_for_deflection.h.
#include "stp/tactics/position_for_deflection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {
namespace {

// Where a shot from `p` would go: the centre of the widest open part of the goal, or the
// goal's centre when nothing is open.
Vec2 goal_point(Vec2 p, const eval::Segment& goal, const std::vector<eval::Circle>& obstacles,
                const eval::AimConfig& config) {
  const std::optional<eval::AimResult> a = eval::aim(p, goal, obstacles, config);
  return a ? a->target_m : goal.midpoint();
}

}  // namespace

double PositionForDeflection::turn_factor(Vec2 ball, Vec2 point, Vec2 goal_point) {
  const Vec2 in = point - ball, out = goal_point - point;
  const double n = in.norm() * out.norm();
  if (n <= 0.0) return 0.0;
  const double cos_turn = std::clamp(in.dot(out) / n, -1.0, 1.0);
  // cos(turn / 2) = sqrt((1 + cos turn) / 2).
  return std::sqrt((1.0 + cos_turn) / 2.0);
}

PositionForDeflection::PositionForDeflection(Region region, PositionForDeflectionConfig config)
    : region_(region), config_(config) {}

TacticOutput PositionForDeflection::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const std::vector<eval::Circle> obstacles = other_robots(b, ctx.robot_id);
  const Vec2 ball = ball_state(b).pos_m;
  const eval::Segment goal = their_goal_mouth(b);
  const eval::Objective value = [&](Vec2 p) {
    const double penalty = config_.penalty_per_m * (p - ball).norm();
    const double open =
        eval::receive_pass_value(p, ball, goal, obstacles, config_.reception_half_width_m,
                                 config_.penalty_per_m) +
        penalty;
    return open * turn_factor(ball, p, goal_point(p, goal, obstacles, config_.aim)) - penalty;
  };
  const RegionSampler::Choice c =
      sampler_.choose(b, region_.resolve(b), value, config_.sampling, ctx.decisions, config_.rules);
  const Vec2 aim = goal_point(c.target_m, goal, obstacles, config_.aim);
  // The bisector of the directions to the ball and to the goal point; when they are opposite
  // (the ball straight through) the goal point alone.
  const Vec2 to_ball = ball - c.target_m, to_aim = aim - c.target_m;
  Vec2 facing = to_aim;
  if (to_ball.norm() > 0.0 && to_aim.norm() > 0.0) {
    const Vec2 bis = to_ball / to_ball.norm() + to_aim / to_aim.norm();
    if (bis.norm() > 1e-6) facing = bis;
  }
  TacticOutput out;
  out.request = position_request(b, c.target_m, std::atan2(facing.y, facing.x),
                                 Placement::kFieldPlayer, config_.rules);
  out.request.params.avoid_ball = true;
  out.debug.target_m = c.target_m;
  out.debug.aim_m = aim;
  char note[48];
  std::snprintf(note, sizeof note, "deflection spot %.2f%s", c.value,
                c.kept_previous ? " kept" : "");
  out.debug.note = note;
  return out;
}

double PositionForDeflection::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id,
                       sampler_.estimate_target(ctx.belief, region_, config_.rules));
}

TacticDeclaration PositionForDeflection::declaration() {
  return {.name = "position_for_deflection",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<PositionForDeflection>};
}

}  // namespace stp::tactics

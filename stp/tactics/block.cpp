// The block tactic; see block.h.
#include "stp/tactics/block.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

Block::Block(double min_m, double max_m, int side_pref, BlockConfig config)
    : min_m_(min_m), max_m_(max_m), side_pref_(std::clamp(side_pref, -1, 1)), config_(config) {}

Block::Choice Block::choose(const world::Belief& belief) const {
  const eval::Segment mouth = our_goal_mouth(belief);
  eval::BallState ball = ball_state(belief);
  // A ball on or behind our goal line would put the evaluation's "front" inside the goal.
  ball.pos_m.x = std::max(ball.pos_m.x, mouth.a.x + belief.ball_radius_m);
  eval::LineDefenseConfig line = config_.line;
  line.robot_radius_m = belief.robot_radius_m;
  line.ball_radius_m = belief.ball_radius_m;

  ObstacleFilter opponents_only;
  opponents_only.own = false;
  std::vector<eval::Circle> obstacles;
  const double touching = belief.robot_radius_m + belief.ball_radius_m;
  for (const eval::Circle& c : robot_circles(belief, opponents_only, belief.ball_radius_m)) {
    if (belief.ball.valid && (c.centre_m - belief.ball.pos_m).norm() <= touching) continue;
    obstacles.push_back(c);
  }

  Choice c;
  c.distance_m = eval::defense_distance(mouth, ball.pos_m, min_m_, max_m_,
                                        belief.robot_radius_m + belief.ball_radius_m);
  // The mouth always has length, so the evaluation always answers.
  const eval::LineDefense d = *eval::defend_line(mouth, c.distance_m, ball, obstacles, line);
  c.on_line_m = d.target_m;
  Vec2 p = d.target_m;
  const double len = d.line.length();
  if (side_pref_ != 0 && len > 0.0) {
    Vec2 u = (d.line.b - d.line.a) / len;
    if (u.y * side_pref_ < 0.0) u = -u;
    p += u * (config_.side_offset_radii * belief.robot_radius_m);
  }
  c.target_m = legal_position(belief, p, Placement::kFieldPlayer, config_.rules);
  return c;
}

TacticOutput Block::run(const TacticContext& ctx) {
  const Choice c = choose(ctx.belief);
  TacticOutput out;
  out.request = position_request(ctx.belief, c.target_m, std::nullopt, Placement::kFieldPlayer,
                                 config_.rules);
  out.request.machine = skills::Machine::kBlock;
  out.debug.target_m = c.target_m;
  char note[48];
  std::snprintf(note, sizeof note, "block d=%.2f side %+d", c.distance_m, side_pref_);
  out.debug.note = note;
  return out;
}

double Block::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, choose(ctx.belief).target_m);
}

TacticDeclaration Block::declaration() {
  return {.name = "block",
          .kinds = {ParamKind::kDistance, ParamKind::kDistance, ParamKind::kSide},
          .required = 3,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto d_min = a.get<double>(0);
            const auto d_max = a.get<double>(1);
            const auto side = a.get<double>(2);
            if (!d_min || !d_max || !side) return nullptr;
            return std::make_unique<Block>(*d_min, *d_max, static_cast<int>(*side));
          }};
}

}  // namespace stp::tactics

// The defend_line tactic; see defend_line.h.
#include "stp/tactics/defend_line.h"

#include <cstdio>
#include <vector>

namespace stp::tactics {

DefendLine::DefendLine(Coordinate c1, Coordinate c2, double min_m, double max_m,
                       DefendLineConfig config)
    : c1_(c1), c2_(c2), min_m_(min_m), max_m_(max_m), config_(config) {}

DefendLine::Choice DefendLine::choose(const world::Belief& belief, int robot_id) const {
  const eval::Segment defended{c1_.resolve(belief), c2_.resolve(belief)};
  const eval::BallState ball = ball_state(belief);
  eval::LineDefenseConfig line = config_.line;
  line.robot_radius_m = belief.robot_radius_m;
  line.ball_radius_m = belief.ball_radius_m;
  Choice c;
  c.distance_m = eval::defense_distance(defended, ball.pos_m, min_m_, max_m_,
                                        belief.robot_radius_m + belief.ball_radius_m);
  const std::vector<eval::Circle> obstacles = other_robots(belief, robot_id);
  const std::optional<eval::LineDefense> d =
      eval::defend_line(defended, c.distance_m, ball, obstacles, line);
  // A segment with no length (c1 = c2) is a point: stand min..max out toward the ball.
  if (d) {
    c.defense_m = d->target_m;
    c.intercept_weight = d->blend.intercept_weight;
  } else {
    const Vec2 v = ball.pos_m - defended.a;
    const double n = v.norm();
    c.defense_m = n > 0.0 ? defended.a + v * (c.distance_m / n) : defended.a;
  }
  c.target_m = legal_position(belief, c.defense_m, Placement::kFieldPlayer, config_.rules);
  return c;
}

namespace {

bool ball_out_of_play(const world::GameState& game) {
  return game.run == world::RunState::kStopped || game.restart_pending();
}

}  // namespace

std::optional<DefendLine::Choice> DefendLine::held_choice(const world::Belief& belief) const {
  if (!held_ || !ball_out_of_play(belief.game)) return std::nullopt;
  if ((ball_state(belief).pos_m - held_->ball_m).norm() > config_.hold_ball_m) return std::nullopt;
  Choice c = held_->choice;
  c.target_m = legal_position(belief, c.defense_m, Placement::kFieldPlayer, config_.rules);
  return c;
}

TacticOutput DefendLine::run(const TacticContext& ctx) {
  const std::optional<Choice> kept = held_choice(ctx.belief);
  const Choice c = kept ? *kept : choose(ctx.belief, ctx.robot_id);
  if (!kept && ball_out_of_play(ctx.belief.game)) {
    held_ = Held{c, ball_state(ctx.belief).pos_m};
  } else if (!kept) {
    held_.reset();
  }
  TacticOutput out;
  out.request = position_request(ctx.belief, c.target_m, std::nullopt, Placement::kFieldPlayer,
                                 config_.rules);
  out.request.machine = skills::Machine::kBlock;
  out.debug.target_m = c.target_m;
  char note[64];
  std::snprintf(note, sizeof note, "defend line d=%.2f intercept=%.2f", c.distance_m,
                c.intercept_weight);
  out.debug.note = note;
  return out;
}

double DefendLine::estimated_time_s(const TacticContext& ctx) const {
  const std::optional<Choice> kept = held_choice(ctx.belief);
  return time_to_reach(ctx.belief, ctx.robot_id,
                       (kept ? *kept : choose(ctx.belief, ctx.robot_id)).target_m);
}

TacticDeclaration DefendLine::declaration() {
  return {.name = "defend_line",
          .kinds = {ParamKind::kCoordinate, ParamKind::kCoordinate, ParamKind::kDistance,
                    ParamKind::kDistance},
          .required = 4,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto p1 = a.get<Coordinate>(0);
            const auto p2 = a.get<Coordinate>(1);
            const auto d_min = a.get<double>(2);
            const auto d_max = a.get<double>(3);
            if (!p1 || !p2 || !d_min || !d_max) return nullptr;
            return std::make_unique<DefendLine>(*p1, *p2, *d_min, *d_max);
          }};
}

}  // namespace stp::tactics

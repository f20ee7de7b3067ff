// The defend_lane tactic; see defend_lane.h.
#include "stp/tactics/defend_lane.h"

#include <optional>
#include <vector>

namespace stp::tactics {

DefendLane::DefendLane(Coordinate c1, Coordinate c2, DefendLaneConfig config)
    : c1_(c1), c2_(c2), config_(config) {}

Vec2 DefendLane::choose(const world::Belief& belief, int robot_id) const {
  const eval::Segment lane{c1_.resolve(belief), c2_.resolve(belief)};
  const std::vector<eval::Circle> obstacles = other_robots(belief, robot_id);
  const std::optional<eval::LaneDefense> d =
      eval::defend_lane(lane, ball_state(belief), obstacles, config_.lane);
  // A lane with no length is a point to hold.
  const Vec2 p = d ? d->target_m : lane.a;
  return legal_position(belief, p, Placement::kFieldPlayer, config_.rules);
}

TacticOutput DefendLane::run(const TacticContext& ctx) {
  const Vec2 t = choose(ctx.belief, ctx.robot_id);
  TacticOutput out;
  out.request =
      position_request(ctx.belief, t, std::nullopt, Placement::kFieldPlayer, config_.rules);
  out.request.machine = skills::Machine::kBlock;
  out.debug.target_m = t;
  out.debug.note = "defend lane";
  return out;
}

double DefendLane::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id, choose(ctx.belief, ctx.robot_id));
}

TacticDeclaration DefendLane::declaration() {
  return {.name = "defend_lane",
          .kinds = {ParamKind::kCoordinate, ParamKind::kCoordinate},
          .required = 2,
          .defaults = {},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto p1 = a.get<Coordinate>(0);
            const auto p2 = a.get<Coordinate>(1);
            if (!p1 || !p2) return nullptr;
            return std::make_unique<DefendLane>(*p1, *p2);
          }};
}

}  // namespace stp::tactics

// The position_for_pass tactic; see position_for_pass.h.
#include "stp/tactics/position_for_pass.h"

#include <cstdio>
#include <vector>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

PositionForPass::PositionForPass(Region region, PositionForPassConfig config)
    : region_(region), config_(config) {}

TacticOutput PositionForPass::run(const TacticContext& ctx) {
  const world::Belief& b = ctx.belief;
  const std::vector<eval::Circle> obstacles = other_robots(b, ctx.robot_id);
  const Vec2 ball = ball_state(b).pos_m;
  const eval::Segment goal = their_goal_mouth(b);
  const eval::Objective value = [&](Vec2 p) {
    return eval::receive_pass_value(p, ball, goal, obstacles, config_.reception_half_width_m,
                                    config_.penalty_per_m);
  };
  const RegionSampler::Choice c =
      sampler_.choose(b, region_.resolve(b), value, config_.sampling, ctx.decisions, config_.rules);
  TacticOutput out;
  out.request =
      position_request(b, c.target_m, std::nullopt, Placement::kFieldPlayer, config_.rules);
  out.request.params.avoid_ball = true;
  out.debug.target_m = c.target_m;
  char note[48];
  std::snprintf(note, sizeof note, "pass spot %.2f%s", c.value, c.kept_previous ? " kept" : "");
  out.debug.note = note;
  return out;
}

double PositionForPass::estimated_time_s(const TacticContext& ctx) const {
  return time_to_reach(ctx.belief, ctx.robot_id,
                       sampler_.estimate_target(ctx.belief, region_, config_.rules));
}

TacticDeclaration PositionForPass::declaration() {
  return {.name = "position_for_pass",
          .kinds = {ParamKind::kRegion},
          .required = 1,
          .defaults = {},
          .aliases = {},
          .make = make_from_region<PositionForPass>};
}

}  // namespace stp::tactics

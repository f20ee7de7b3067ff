// The mark tactic; see mark.h.
#include "stp/tactics/mark.h"

#include <algorithm>
#include <vector>

#include "stp/tactics/tactic_geometry.h"

namespace stp::tactics {

const char* to_string(MarkMode m) {
  switch (m) {
    case MarkMode::kBall:
      return "ball";
    case MarkMode::kOurGoal:
      return "our_goal";
    case MarkMode::kTheirGoal:
      return "their_goal";
    case MarkMode::kShot:
      return "shot";
  }
  return "ball";
}

Mark::Mark(OpponentRoleRef orole, MarkMode mode, MarkConfig config)
    : orole_(orole), mode_(mode), config_(config) {}

std::optional<Mark::Choice> Mark::choose(const TacticContext& ctx) const {
  const world::Belief& b = ctx.belief;
  const world::OwnRobot* me = b.robot(ctx.robot_id);
  if (me == nullptr) return std::nullopt;
  const std::optional<int> track = ctx.roles.opponent_of_role(orole_.orole);
  const world::Opponent* opp = track ? b.opponent(*track) : nullptr;
  Choice c;
  if (opp == nullptr) {
    c.target_m = legal_position(b, me->pos_m, Placement::kFieldPlayer, config_.rules);
    return c;
  }
  const Vec2 from = opp->pos_m + opp->vel_mps * config_.lead_s;
  // How much room the thing itself needs in front of the marker's centre.
  double thing_room = b.robot_radius_m;
  switch (mode_) {
    case MarkMode::kBall:
      c.thing_m = ball_state(b).pos_m;
      thing_room += b.ball_radius_m;
      break;
    case MarkMode::kOurGoal:
      c.thing_m = b.our_goal();
      break;
    case MarkMode::kTheirGoal:
      c.thing_m = b.their_goal();
      break;
    case MarkMode::kShot: {
      ObstacleFilter others;
      others.skip_own_id = ctx.robot_id;  // the marker must not choose the aim it then blocks
      others.skip_opponent_track = opp->track_id;
      const std::vector<eval::Circle> obstacles = robot_circles(b, others, b.ball_radius_m);
      const std::optional<eval::AimResult> a =
          eval::aim(from, our_goal_mouth(b), obstacles, config_.aim, last_shot_aim_m_);
      c.shot_aim_m = a ? a->target_m : b.our_goal();
      c.thing_m = c.shot_aim_m;
      break;
    }
  }
  const Vec2 v = *c.thing_m - from;
  const double gap = v.norm();
  // Nominal distance, shortened when the thing is nearer, but never into the opponent.
  const double d = std::max(std::min(config_.distance_radii * b.robot_radius_m, gap - thing_room),
                            2.0 * b.robot_radius_m);
  const Vec2 p = gap > 0.0 ? from + v * (d / gap) : from;
  c.target_m = legal_position(b, p, Placement::kFieldPlayer, config_.rules);
  return c;
}

TacticOutput Mark::run(const TacticContext& ctx) {
  TacticOutput out;
  const std::optional<Choice> c = choose(ctx);
  if (!c) {
    out.debug.note = "mark: not seen";
    return out;  // Stop
  }
  if (mode_ == MarkMode::kShot) last_shot_aim_m_ = c->shot_aim_m;
  out.request = position_request(ctx.belief, c->target_m, std::nullopt, Placement::kFieldPlayer,
                                 config_.rules);
  out.debug.target_m = c->target_m;
  out.debug.aim_m = c->shot_aim_m;
  out.debug.note = c->thing_m ? std::string("mark from ") + to_string(mode_) : "no opponent";
  return out;
}

double Mark::estimated_time_s(const TacticContext& ctx) const {
  const std::optional<Choice> c = choose(ctx);
  if (!c) return kUnreachable_s;
  return time_to_reach(ctx.belief, ctx.robot_id, c->target_m);
}

TacticDeclaration Mark::declaration() {
  return {.name = "mark",
          .kinds = {ParamKind::kOpponentRole, ParamKind::kMarkMode},
          .required = 1,
          .defaults = {Keyword{"ball"}},
          .aliases = {},
          .make = [](const TacticArgs& a) -> std::unique_ptr<Tactic> {
            const auto orole = a.get<OpponentRoleRef>(0);
            const auto mode = a.get<Keyword>(1);
            if (!orole || !mode) return nullptr;
            const std::string& w = mode->word;
            const MarkMode m = w == "ball"         ? MarkMode::kBall
                               : w == "our_goal"   ? MarkMode::kOurGoal
                               : w == "their_goal" ? MarkMode::kTheirGoal
                                                   : MarkMode::kShot;
            return std::make_unique<Mark>(*orole, m);
          }};
}

}  // namespace stp::tactics

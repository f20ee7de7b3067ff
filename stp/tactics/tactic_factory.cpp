// The tactic factory: a parsed tactic line to its tactic object (Table 2). The parser has
// checked every parameter against the tactic's signature (tactic_parser.cpp), so the gets below
// cannot fail for a spec that came from parse_tactic_line; a hand-built spec that does not match
// gets the tactic `stop`, the safe behaviour.
#include <optional>

#include "stp/tactics/active_def.h"
#include "stp/tactics/block.h"
#include "stp/tactics/charge_ball.h"
#include "stp/tactics/clear.h"
#include "stp/tactics/defend_lane.h"
#include "stp/tactics/defend_line.h"
#include "stp/tactics/defend_point.h"
#include "stp/tactics/defend_zone.h"
#include "stp/tactics/dribble_to_position.h"
#include "stp/tactics/dribble_to_region.h"
#include "stp/tactics/dribble_to_shoot.h"
#include "stp/tactics/goalie.h"
#include "stp/tactics/mark.h"
#include "stp/tactics/pass.h"
#include "stp/tactics/position.h"
#include "stp/tactics/position_for_deflection.h"
#include "stp/tactics/position_for_kick.h"
#include "stp/tactics/position_for_loose_ball.h"
#include "stp/tactics/position_for_pass.h"
#include "stp/tactics/position_for_penalty.h"
#include "stp/tactics/position_for_rebound.h"
#include "stp/tactics/position_for_start.h"
#include "stp/tactics/receive_deflection.h"
#include "stp/tactics/receive_pass.h"
#include "stp/tactics/shoot.h"
#include "stp/tactics/spin_to_region.h"
#include "stp/tactics/steal.h"
#include "stp/tactics/stop.h"
#include "stp/tactics/tactic_spec.h"
#include "stp/tactics/velocity.h"

namespace stp::tactics {

namespace {

// Typed access to a spec's parameters; nullopt when absent or of another type.
class Params {
 public:
  explicit Params(const TacticSpec& spec) : spec_(spec) {}
  template <typename T>
  std::optional<T> get(std::size_t i) const {
    if (i >= spec_.params.size()) return std::nullopt;
    if (const T* v = std::get_if<T>(&spec_.params[i])) return *v;
    return std::nullopt;
  }
  std::size_t size() const { return spec_.params.size(); }

 private:
  const TacticSpec& spec_;
};

std::unique_ptr<Tactic> make_shoot(const Params& p) {
  const std::string mode = p.get<Keyword>(0).value_or(Keyword{"aim"}).word;
  if (mode == "noaim") return std::make_unique<Shoot>(ShootMode::kNoAim, std::nullopt);
  if (mode == "deflect") return std::make_unique<Shoot>(ShootMode::kDeflect, p.get<RoleRef>(1));
  return std::make_unique<Shoot>(ShootMode::kAim, std::nullopt);
}

MarkMode mark_mode(const std::string& word) {
  if (word == "ball") return MarkMode::kBall;
  if (word == "our_goal") return MarkMode::kOurGoal;
  if (word == "their_goal") return MarkMode::kTheirGoal;
  return MarkMode::kShot;
}

// The tactics whose parameters are all present; nullptr when the spec does not match.
std::unique_ptr<Tactic> make_checked(const TacticSpec& spec) {
  const Params p(spec);
  const std::string& n = spec.name;
  const auto region = p.get<Region>(0);
  const auto c0 = p.get<Coordinate>(0);
  const auto c1 = p.get<Coordinate>(1);
  const auto d0 = p.get<double>(0);
  const auto d1 = p.get<double>(1);
  const auto d2 = p.get<double>(2);
  const auto d3 = p.get<double>(3);
  if (n == "shoot") return make_shoot(p);
  if (n == "steal") return std::make_unique<Steal>(c0);
  if (n == "clear") return std::make_unique<Clear>();
  if (n == "active_def") return std::make_unique<ActiveDef>(c0);
  if (n == "pass" && p.get<RoleRef>(0)) return std::make_unique<Pass>(*p.get<RoleRef>(0));
  if (n == "dribble_to_shoot" && region) return std::make_unique<DribbleToShoot>(*region);
  if (n == "dribble_to_region" && region) return std::make_unique<DribbleToRegion>(*region);
  if (n == "spin_to_region" && region) return std::make_unique<SpinToRegion>(*region);
  if (n == "receive_pass") return std::make_unique<ReceivePass>();
  if (n == "receive_deflection") return std::make_unique<ReceiveDeflection>();
  if (n == "dribble_to_position" && c0 && d1) return std::make_unique<DribbleToPosition>(*c0, *d1);
  if (n == "position_for_start" && c0 && d1) return std::make_unique<PositionForStart>(*c0, *d1);
  if (n == "position_for_kick") return std::make_unique<PositionForKick>();
  if (n == "position_for_penalty") return std::make_unique<PositionForPenalty>();
  if (n == "charge_ball") return std::make_unique<ChargeBall>();
  if (n == "position_for_loose_ball" && region)
    return std::make_unique<PositionForLooseBall>(*region);
  if (n == "position_for_rebound" && region) return std::make_unique<PositionForRebound>(*region);
  if (n == "position_for_pass" && region) return std::make_unique<PositionForPass>(*region);
  if (n == "position_for_deflection" && region)
    return std::make_unique<PositionForDeflection>(*region);
  if (n == "defend_line" && c0 && c1 && d2 && d3)
    return std::make_unique<DefendLine>(*c0, *c1, *d2, *d3);
  if (n == "defend_point" && c0 && d1 && d2) return std::make_unique<DefendPoint>(*c0, *d1, *d2);
  if (n == "defend_lane" && c0 && c1) return std::make_unique<DefendLane>(*c0, *c1);
  if (n == "block" && d0 && d1 && d2)
    return std::make_unique<Block>(*d0, *d1, static_cast<int>(*d2));
  if (n == "mark" && p.get<OpponentRoleRef>(0) && p.get<Keyword>(1))
    return std::make_unique<Mark>(*p.get<OpponentRoleRef>(0), mark_mode(p.get<Keyword>(1)->word));
  if (n == "goalie") return std::make_unique<Goalie>();
  if (n == "stop") return std::make_unique<Stop>();
  if (n == "velocity" && d0 && d1 && d2) return std::make_unique<Velocity>(*d0, *d1, *d2);
  if (n == "position" && c0 && d1) return std::make_unique<Position>(*c0, *d1);
  if (n == "defend_zone" && region) return std::make_unique<DefendZone>(*region);
  return nullptr;
}

}  // namespace

std::unique_ptr<Tactic> make_tactic(const TacticSpec& spec) {
  if (std::unique_ptr<Tactic> t = make_checked(spec)) return t;
  return std::make_unique<Stop>();
}

}  // namespace stp::tactics

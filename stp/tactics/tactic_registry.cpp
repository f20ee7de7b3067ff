// The tactic registry; see tactic_registry.h. One line per tactic, in Table 2's order: the
// active tactics, then the non-active ones, then the arena's additions (docs/play-language.md).
#include "stp/tactics/tactic_registry.h"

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
#include "stp/tactics/velocity.h"

namespace stp::tactics {

std::span<const TacticDeclaration> tactic_registry() {
  static const std::vector<TacticDeclaration> table = {
      Shoot::declaration(),
      Steal::declaration(),
      Clear::declaration(),
      ActiveDef::declaration(),
      Pass::declaration(),
      DribbleToShoot::declaration(),
      DribbleToRegion::declaration(),
      SpinToRegion::declaration(),
      ReceivePass::declaration(),
      ReceiveDeflection::declaration(),
      DribbleToPosition::declaration(),
      PositionForStart::declaration(),
      PositionForKick::declaration(),
      PositionForPenalty::declaration(),
      ChargeBall::declaration(),
      PositionForLooseBall::declaration(),
      PositionForRebound::declaration(),
      PositionForPass::declaration(),
      PositionForDeflection::declaration(),
      DefendLine::declaration(),
      DefendPoint::declaration(),
      DefendLane::declaration(),
      Block::declaration(),
      Mark::declaration(),
      Goalie::declaration(),
      Stop::declaration(),
      Velocity::declaration(),
      Position::declaration(),
      DefendZone::declaration(),
  };
  return table;
}

const TacticDeclaration* find_tactic(std::string_view name) {
  for (const TacticDeclaration& d : tactic_registry()) {
    if (d.name == name) return &d;
    for (std::string_view alias : d.aliases)
      if (alias == name) return &d;
  }
  return nullptr;
}

std::vector<std::string_view> tactic_names() {
  std::vector<std::string_view> names;
  for (const TacticDeclaration& d : tactic_registry()) names.push_back(d.name);
  return names;
}

std::unique_ptr<Tactic> make_tactic(const TacticSpec& spec, const TacticTuning& tuning) {
  if (const TacticDeclaration* d = find_tactic(spec.name))
    if (std::unique_ptr<Tactic> t = d->make(TacticArgs(spec, &tuning))) return t;
  return std::make_unique<Stop>();
}

}  // namespace stp::tactics

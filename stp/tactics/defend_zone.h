// The `defend_zone <region>` tactic (an arena addition to the paper's Table 2, non-active, for
// zonal defense; its parameter is a region of section 5.2.3, absolute or following the ball):
// the robot owns a zone of the field and stays in it, where it best cuts the ball's way to our
// goal. The way is the segment from the ball to the centre of our goal mouth:
//  - when the segment crosses the zone, the robot stands at the first point of it inside the
//    zone as seen from the ball (a stand-off short of the ball at the nearest), so that it steps
//    up to meet a ball that comes into its zone and stands goal-side of it;
//  - when the segment misses the zone, at the point of the zone nearest the segment, so that a
//    zone away from the ball leans toward the ball's side: a team of zones shifts with the ball,
//    as a zonal defense does, without anyone leaving its zone to follow an attacker.
// No tactic of Table 2 does this: defend_point and defend_line guard a fixed point or segment
// at a distance, mark follows an opponent, and a position_for_* samples for our own use. Faces
// the ball, keeps the placement rules (position.h), through the Block machine.
//
//     our goal G ]. . . . . . . . . . . o ball          zone A: the segment crosses it,
//                  \   +------+                          the robot at its edge nearest the ball
//                   `. | A  x |
//                      +------+      +-----+
//                                    | B x |  zone B: its point nearest the segment
//                                    +-----+
#pragma once

#include <string_view>

#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct DefendZoneConfig {
  // Beyond the robot's and the ball's radii, between the defender's edge and the ball (as
  // defend_point's): it guards the ball's way, it does not run into the ball.
  double ball_gap_m = 0.05;
  PlacementRules rules;
};

// The point of the region nearest p (p itself when inside).
Vec2 region_closest_point(const eval::Region& region, Vec2 p);

// The zone defense's point (before the placement rules): see the header comment. `stand_off_m`
// is the least distance from the ball along the segment ball-goal.
Vec2 zone_defense_point(const eval::Region& zone, Vec2 ball_m, Vec2 goal_m, double stand_off_m);

class DefendZone : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit DefendZone(Region zone, DefendZoneConfig config = {});
  std::string_view name() const override { return "defend_zone"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 choose(const world::Belief& belief) const;  // legal

  Region zone_;
  DefendZoneConfig config_;
};

}  // namespace stp::tactics

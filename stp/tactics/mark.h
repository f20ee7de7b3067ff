// The `mark <orole> (ball | our_goal | their_goal | shot)` tactic (paper, Table 2, non-active;
// Table 8: `mark 0 from_shot`): stay close to the opponent bound to opponent role `orole`
// (the play's OROLE line, section 5.2.4), between it and
//   ball:       the ball (deny it a pass),
//   our_goal:   the centre of our goal,
//   their_goal: the centre of their goal,
//   shot:       the point of our goal mouth it would aim at (eval::aim from the opponent
//               through our goal mouth past the other robots, section 4.3: "the same evaluation
//               ... for opponents aiming at our goal"), with the aim's hysteresis.
// The marker stands about 2.5 robot radii from the opponent's centre toward that thing (a
// robot's width of room between them: close enough to block, not so close it fouls), nearer
// when the thing itself is closer, and leads the opponent by its velocity a little so it does
// not trail a moving one. Without a bound opponent (none yet, or tracking lost it) it holds
// its place facing the ball. Faces the ball; keeps the placement rules (position.h).
//
//     opponent (X)--2.5 R--> m ---------------> thing
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

enum class MarkMode { kBall, kOurGoal, kTheirGoal, kShot };

const char* to_string(MarkMode m);

struct MarkConfig {
  double distance_radii = 2.5;  // from the opponent's centre, in robot radii
  // Lead on the opponent's velocity: about the time the marker needs to react (three frames).
  double lead_s = 0.1;
  eval::AimConfig aim;  // for `shot`
  PlacementRules rules;
};

class Mark : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  Mark(OpponentRoleRef orole, MarkMode mode, MarkConfig config = {});
  std::string_view name() const override { return "mark"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  struct Choice {
    Vec2 target_m;                   // legal
    std::optional<Vec2> thing_m;     // what the opponent is kept from; none without an opponent
    std::optional<Vec2> shot_aim_m;  // `shot`: where the opponent would aim
  };
  // nullopt when the robot itself is not in the belief.
  std::optional<Choice> choose(const TacticContext& ctx) const;

  OpponentRoleRef orole_;
  MarkMode mode_;
  MarkConfig config_;
  std::optional<Vec2> last_shot_aim_m_;  // the aim's hysteresis
};

}  // namespace stp::tactics

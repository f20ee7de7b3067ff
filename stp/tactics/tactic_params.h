// The typed parameters of a tactic (paper, Table 2), as the play language gives them
// (section 5.2.3; DESIGN.md section 6): coordinates in the team frame, absolute `{x y}` or
// relative to the ball `{B x y}`, regions `{R c1 c2 width}` (a rectangle along c1-c2) and
// `{C c radius}` (a disc), teammate roles and opponent roles by number. Values are stored in SI
// units (the parser converts millimetres and degrees). A coordinate is resolved against the
// belief of the frame it is used in, so a ball-relative target moves with the ball.
#pragma once

#include <variant>

#include "sim/wire/vec2.h"
#include "stp/eval/sample_target.h"
#include "stp/world/belief.h"

namespace stp::tactics {

using sim::wire::Vec2;

// Section 5.2.3: "the positive y-axis can also be specified to depend on the side of the field
// that the ball is on, the side of field that the majority of the opponents are on, or even a
// combination of these two factors". Two spellings, both accepted without a flag
// (docs/play-language.md):
//
// The paper's form: single letters after `{`, separated by spaces, in any order:
//   A  absolute origin (the default)        B  origin at the ball
//   S  +y toward the ball's side             O  +y toward the side with most opponents
//   S O together: the sign of the sum (ball side + opponents' side), the ball's side on a tie
//   D  dynamic: the side is recomputed every frame; without it the side is fixed when the tactic
//      starts (bind_sides), so a robot does not swap sides each time the ball crosses y = 0.
//      A ball origin always follows the ball.
// The CMDragons'02 form: one word of run-together letters, `{BB 100 0}`, `{BBd 100 0}`:
//   first the side (A none, B ball's side, S strong side = opponents', O the ball's side when the
//   ball is wider than the goal mouth, else the opponents', G the GUI's side = none here), then
//   the origin (A absolute, B ball), then `d` for dynamic. Without `d` both the side and a ball
//   origin are fixed when the tactic starts (the ball origin becomes the ball's position then).
// A side is +1 for y >= 0 (the ball on the line counts as the + side).
enum class YAxis { kFixed, kBallSide, kOpponentSide, kCombined, kBallOrOpponentSide };

struct Coordinate {
  enum class Origin { kAbsolute, kBall };
  Origin origin = Origin::kAbsolute;
  Vec2 offset_m;
  YAxis axis = YAxis::kFixed;
  bool dynamic = false;
  // The CMDragons'02 form without `d`: a ball origin is taken where the ball is when the tactic
  // starts, not followed (only with Origin::kBall).
  bool origin_fixed_at_start = false;
  bool operator==(const Coordinate&) const = default;

  Vec2 resolve(const world::Belief& belief) const;
  // The side sign the axis gives now (+1 or -1; +1 for kFixed).
  int side(const world::Belief& belief) const;
  // A non-dynamic side-dependent coordinate with its side fixed from this belief: the y offset
  // multiplied by the side, and the axis made kFixed; a ball origin fixed at start made absolute
  // at the ball's position now. Others are returned unchanged.
  Coordinate bound(const world::Belief& belief) const;
};

struct RectArea {
  Coordinate a;
  Coordinate b;
  double width_m = 0.0;
  bool operator==(const RectArea&) const = default;
};
struct CircleArea {
  Coordinate centre;
  double radius_m = 0.0;
  bool operator==(const CircleArea&) const = default;
};

struct Region {
  std::variant<RectArea, CircleArea> shape;
  bool operator==(const Region&) const = default;

  eval::Region resolve(const world::Belief& belief) const;
  Region bound(const world::Belief& belief) const;
  // The region's centre, resolved (a rectangle's axis midpoint, a disc's centre).
  Vec2 centre(const world::Belief& belief) const;
};

// A teammate by role number. Without a play (a tactic pinned by the team config) role n is the
// robot with id n; a play's executor binds roles to robots.
struct RoleRef {
  int role = 0;
  bool operator==(const RoleRef&) const = default;
};

// An opponent by opponent-role number (the play's OROLE lines).
struct OpponentRoleRef {
  int orole = 0;
  bool operator==(const OpponentRoleRef&) const = default;
};

}  // namespace stp::tactics

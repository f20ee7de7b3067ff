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

struct Coordinate {
  enum class Origin { kAbsolute, kBall };
  Origin origin = Origin::kAbsolute;
  Vec2 offset_m;
  bool operator==(const Coordinate&) const = default;

  Vec2 resolve(const world::Belief& belief) const;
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
  // The region's centre, resolved (a rectangle's axis midpoint, a disc's centre).
  Vec2 centre(const world::Belief& belief) const;
};

// A teammate by role number. Without a play (this pinned tactics) role n is the robot
// with id n; the play executor will bind roles to robots.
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

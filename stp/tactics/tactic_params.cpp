// Resolving tactic parameters against a belief; see tactic_params.h.
#include "stp/tactics/tactic_params.h"

#include "stp/tactics/tactic_spec.h"

#include <cmath>

namespace stp::tactics {

namespace {

int sign_of(double v) {
  return v >= 0.0 ? 1 : -1;
}

int opponents_side(const world::Belief& belief) {
  int sum = 0;
  for (const world::Opponent& o : belief.opponents) sum += sign_of(o.pos_m.y);
  return sum == 0 ? 0 : sign_of(sum);
}

}  // namespace

int Coordinate::side(const world::Belief& belief) const {
  const int ball = sign_of(belief.ball.pos_m.y);
  switch (axis) {
    case YAxis::kFixed:
      return 1;
    case YAxis::kBallSide:
      return ball;
    case YAxis::kOpponentSide: {
      const int o = opponents_side(belief);
      return o == 0 ? ball : o;
    }
    case YAxis::kCombined: {
      const int sum = ball + opponents_side(belief);
      return sum == 0 ? ball : sign_of(sum);
    }
    case YAxis::kBallOrOpponentSide: {
      // CMDragons'02 `O`: a ball out wide decides the side; near the middle the opponents do.
      if (std::abs(belief.ball.pos_m.y) > 0.5 * belief.field.goal_width_m) return ball;
      const int o = opponents_side(belief);
      return o == 0 ? ball : o;
    }
  }
  return 1;
}

Vec2 Coordinate::resolve(const world::Belief& belief) const {
  const Vec2 offset{offset_m.x, offset_m.y * side(belief)};
  if (origin == Origin::kBall) return belief.ball.pos_m + offset;
  return offset;
}

Coordinate Coordinate::bound(const world::Belief& belief) const {
  Coordinate c = *this;
  if (!dynamic && axis != YAxis::kFixed) {
    c.offset_m.y *= side(belief);
    c.axis = YAxis::kFixed;
  }
  if (origin_fixed_at_start && origin == Origin::kBall) {
    c.offset_m = belief.ball.pos_m + c.offset_m;
    c.origin = Origin::kAbsolute;
    c.origin_fixed_at_start = false;
  }
  return c;
}

Region Region::bound(const world::Belief& belief) const {
  Region r = *this;
  if (auto* rect = std::get_if<RectArea>(&r.shape)) {
    rect->a = rect->a.bound(belief);
    rect->b = rect->b.bound(belief);
  } else {
    auto& c = std::get<CircleArea>(r.shape);
    c.centre = c.centre.bound(belief);
  }
  return r;
}

eval::Region Region::resolve(const world::Belief& belief) const {
  if (const auto* r = std::get_if<RectArea>(&shape)) {
    return eval::RectRegion{{r->a.resolve(belief), r->b.resolve(belief)}, r->width_m};
  }
  const CircleArea& c = std::get<CircleArea>(shape);
  return eval::CircleRegion{{c.centre.resolve(belief), c.radius_m}};
}

Vec2 Region::centre(const world::Belief& belief) const {
  if (const auto* r = std::get_if<RectArea>(&shape)) {
    return (r->a.resolve(belief) + r->b.resolve(belief)) * 0.5;
  }
  return std::get<CircleArea>(shape).centre.resolve(belief);
}

TacticSpec bind_sides(const TacticSpec& spec, const world::Belief& belief) {
  TacticSpec out = spec;
  for (TacticParam& p : out.params) {
    if (auto* c = std::get_if<Coordinate>(&p)) *c = c->bound(belief);
    if (auto* r = std::get_if<Region>(&p)) *r = r->bound(belief);
  }
  return out;
}

}  // namespace stp::tactics

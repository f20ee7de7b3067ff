// Resolving tactic parameters against a belief; see tactic_params.h.
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

Vec2 Coordinate::resolve(const world::Belief& belief) const {
  if (origin == Origin::kBall) return belief.ball.pos_m + offset_m;
  return offset_m;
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

}  // namespace stp::tactics

// Lane defense: the nearest point of the lane to the ball blended with the ball's crossing
// (paper, section 4.3); see defend_lane.h.
#include "stp/eval/defend_lane.h"

#include <algorithm>

namespace stp::eval {

std::optional<LaneDefense> defend_lane(const Segment& lane, const BallState& ball,
                                       std::span<const Circle> obstacles,
                                       const LaneDefenseConfig& config) {
  const double len = lane.length();
  if (len <= 0.0) return std::nullopt;
  const Vec2 u = (lane.b - lane.a) / len;
  const double sigma = config.static_sigma_fraction * len;
  const LineGaussian stat{u.dot(closest_point(lane, ball.pos_m) - lane.a), sigma * sigma};
  LaneDefense d;
  d.blend = blend(stat, crossing_gaussian(lane, ball, obstacles, config.crossing));
  d.target_m = lane.a + u * std::clamp(d.blend.blended.mean_m, 0.0, len);
  return d;
}

}  // namespace stp::eval

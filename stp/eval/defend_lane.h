// Lane defense (paper, section 4.3, "defending along a given line", and Table 2's
// `defend_lane <coordinate-1> <coordinate-2>`): stay on a lane segment (a passing lane, the
// line between the ball's side and a receiver) and block the ball through it. As CMDragons'
// defend_on_line: the static part is the lane's point nearest the ball, with a standard
// deviation of a quarter of the lane's length, blended with the ball's predicted crossing of
// the lane (ball_crossing.h) by the same product of Gaussians as the line defense.
#pragma once

#include <optional>
#include <span>

#include "stp/eval/ball_crossing.h"
#include "stp/eval/line_gaussian.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct LaneDefenseConfig {
  double static_sigma_fraction = 0.25;  // of the lane's length (CMDragons)
  CrossingConfig crossing;
};

struct LaneDefense {
  Vec2 target_m;       // on the lane
  DefenseBlend blend;  // along the lane from lane.a
};

// nullopt when the lane has no length.
std::optional<LaneDefense> defend_lane(const Segment& lane, const BallState& ball,
                                       std::span<const Circle> obstacles,
                                       const LaneDefenseConfig& config = {});

}  // namespace stp::eval

// Aim evaluation (paper, section 4.3, "Aim Evaluations"): the open angles from a point (the
// ball at a kicker, an opponent with the ball) through a target segment (a goal mouth, a
// teammate's reception segment) past circular obstacles, and the choice of the largest one
// with additive hysteresis toward the last choice while it is still open.
//
//            a ____________ the target segment
//             |    |####|
//     open    |    |####|  <- an obstacle's shadow
//     angle ->|    |####|
//             b      (o)        p = kicker
//                          p
//
// Each obstacle of radius r whose centre is at distance d and angle phi from p shadows the
// directions [phi - asin(r/d), phi + asin(r/d)] (the tangent cone of a disc); the shadows are
// clipped to the segment's angular span, sorted and swept, and the gaps that remain are the
// open intervals. This is the angular sweep of CMDragons' aim evaluation (Browning et al.
// 2004; Bowling, CMDragons'02 evaluation.cc), written here from the geometry.
//
// Degenerate inputs give no open angle rather than a sentinel: a point on the segment's line
// (the segment has no angular span), and a point inside an obstacle (every ray starts inside
// it). Obstacles behind the point shadow nothing in front of it, and obstacles wholly beyond
// the segment's line (a goalie inside the goal box, a robot behind a receiver) are ignored.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "stp/eval/shapes.h"

namespace stp::eval {

struct AimConfig {
  // Additive hysteresis: the interval holding the last target is kept while its width plus
  // this margin is at least the best width. 0.05 rad is about 3 degrees, the size of the
  // frame-to-frame jitter of a shadow 1 m away under 3 mm tracking noise (section 4.1).
  double hysteresis_rad = 0.05;
  // Standard deviation of the kick direction, for the score (the robot's heading error plus
  // the kicker's spread; 0.03 rad is 3 cm at 1 m). Zero scores every open interval 1.
  double kick_direction_std_rad = 0.03;
  // Gaps narrower than this are not open (they are rounding, not a way through).
  double min_open_width_rad = 1e-9;
  bool operator==(const AimConfig&) const = default;
};

// An interval of directions, counter-clockwise from lo_rad to hi_rad. lo_rad is in (-pi, pi];
// hi_rad = lo_rad + width, so it may exceed pi (compare directions modulo 2 pi).
struct AngleInterval {
  double lo_rad = 0.0;
  double hi_rad = 0.0;
  bool operator==(const AngleInterval&) const = default;
  double width_rad() const { return hi_rad - lo_rad; }
  double centre_rad() const { return 0.5 * (lo_rad + hi_rad); }
};

struct AimResult {
  Vec2 target_m;             // where the chosen direction meets the segment
  double direction_rad = 0;  // from the point to the target, in (-pi, pi]
  AngleInterval interval;    // the chosen open interval; direction is its centre
  double width_rad = 0;      // of the chosen interval
  double span_rad = 0;       // of the whole segment seen from the point
  // Probability that a kick with Gaussian direction noise (kick_direction_std_rad) centred
  // on the direction stays inside the interval: erf(width / (2 sqrt(2) sigma)).
  double score = 0;
  bool kept_previous = false;  // hysteresis kept the interval holding the previous target
  bool operator==(const AimResult&) const = default;
};

// The open intervals from `from` through `target`, in counter-clockwise order. Empty when the
// segment is fully blocked or degenerate.
std::vector<AngleInterval> open_intervals(Vec2 from, const Segment& target,
                                          std::span<const Circle> obstacles,
                                          const AimConfig& config = {});

// The best open interval (the widest; on a tie the first counter-clockwise), or the one holding
// `previous_target_m` if hysteresis keeps it. nullopt when nothing is open.
std::optional<AimResult> aim(Vec2 from, const Segment& target, std::span<const Circle> obstacles,
                             const AimConfig& config = {},
                             std::optional<Vec2> previous_target_m = std::nullopt);

}  // namespace stp::eval

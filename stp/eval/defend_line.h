// Line defense (paper, section 4.3, "Defensive Evaluations"): where a defender should stand on
// a defense line in front of a defended segment (usually our goal mouth) against the ball.
//
//              o ball      shots from the ball to either end of the defended segment
//             / \ .        cross the defense line at p1 and p2
//       p1 --+-x-+-- p2    <- the defense line, `distance_m` in front of the segment
//           /     \ .
//     a ===+=======+=== b  <- the defended segment
//
// Two Gaussians along the defense line are multiplied (line_gaussian.h):
// - static kick: a ball that could be kicked at any angle from where it is. The robot (radius
//   R) blocks the shot to a's end from p1' = p1 moved inward by R / sin(theta1), theta1 the
//   angle between that shot and the line, and likewise p2'. The ball needs time d1/vb and
//   d2/vb to reach them (d_i = |ball - p_i'|), the robot |x - p_i'|/vr; equal margins at both
//   ends give |x - p1'| = |p1' p2'| d1 / (d1 + d2). Its standard deviation is a quarter of
//   |p1' p2'| (CMDragons' defend_line_static). Obstacles (other defenders, opponents) make
//   the static part guard only the largest open interval of the segment as seen from the
//   ball (aim.h), which shifts and narrows it.
// - interception: the ball's predicted crossing of the line with its tracker uncertainty
//   (ball_crossing.h). A slow ball crosses late and uncertainly, a wide flat Gaussian that
//   barely moves the product; a fast one gives a narrow tall Gaussian that dominates, so the
//   defender slides smoothly from guarding to intercepting with no mode switch (section 4.3).
//
// A ball closer to the defended segment than the defense line is treated as if it were just
// in front of the line (the static geometry needs the ball beyond it), as CMDragons does.
#pragma once

#include <optional>
#include <span>

#include "stp/eval/aim.h"
#include "stp/eval/ball_crossing.h"
#include "stp/eval/line_gaussian.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct LineDefenseConfig {
  double robot_radius_m = 0.09;   // 180 mm robots (paper, section 2.1)
  double ball_radius_m = 0.0215;  // SSL rules
  // Static standard deviation as a fraction of the guarded width (CMDragons: a quarter).
  double static_sigma_fraction = 0.25;
  CrossingConfig crossing;
  AimConfig aim;  // for the open part of the segment when there are obstacles
};

struct LineDefense {
  Vec2 target_m;       // where to stand, on `line`
  Segment line;        // p1 to p2: the shots' crossings of the defense line
  DefenseBlend blend;  // the Gaussians along `line`, from line.a, for debugging
};

// The defense line `distance_m` (>= 0) in front of `defended` on the ball's side. nullopt when
// the defended segment has no length (guard a point with defend_point instead).
std::optional<LineDefense> defend_line(const Segment& defended, double distance_m,
                                       const BallState& ball, std::span<const Circle> obstacles,
                                       const LineDefenseConfig& config = {});

// The distance in front of the segment at which to defend for a `defend_line c1 c2 min max`
// (paper, Table 2): max when the ball is straight in front of the segment's centre, shrinking
// toward min as it moves to the side (cosine of the ball's angle off the perpendicular), and
// never past the ball. As CMDragons' defend_line.
double defense_distance(const Segment& defended, Vec2 ball_m, double min_m, double max_m,
                        double ball_clearance_m);

}  // namespace stp::eval

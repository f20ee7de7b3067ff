// Deflection evaluation (paper, section 4.3 and Table 3, line 8: `evaluation.deflection(j)`):
// can teammate j, standing where it is, take a ball kicked from where the ball lies and send it
// on into their goal with one touch (the one-shot pass of section 6.1 and Fig. 5)? Three things
// must hold, and the score is their product, so that it reads like the direct shot's score (a
// probability of success) and Table 3 can compare the two:
//   - the pass: the lane from the ball to a reception segment at the teammate (a robot width,
//     across the pass) is open; eval::aim's score for that segment;
//   - the shot: the goal is open from the teammate; eval::aim's score for the goal mouth;
//   - the turn: the ball must change direction by the deflection angle (between the pass and the
//     shot); cos(angle / 2), and nothing past max_angle_rad, where a flat kicker cannot redirect
//     a moving ball any more.
//
//        goal |        shot
//             |  <------------ (j)   <- teammate, reception segment across the pass
//             |                 ^
//             |                 |  pass          deflection angle: between pass and shot
//             |                (b) ball
//
// No answer (nullopt) when the lane or the goal is blocked, the turn is too sharp, or the
// teammate is too near the ball to be passed to.
#pragma once

#include <optional>
#include <span>

#include "stp/eval/aim.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct DeflectionConfig {
  // Half the reception segment: a robot's radius, so the segment is a robot width (its flat
  // front and the sides the ball may glance off).
  double reception_half_width_m = 0.09;
  // The sharpest turn a one-touch kick makes usefully; at 90 degrees the ball meets the kicker
  // plate side-on and the deflected ball keeps little of its speed.
  double max_angle_rad = 1.5707963267948966;
  // A teammate nearer than this is not a pass target (the kicker would hit it).
  double min_pass_m = 0.3;
  AimConfig pass_aim;
  AimConfig shot_aim;
  bool operator==(const DeflectionConfig&) const = default;
};

struct DeflectionResult {
  double score = 0.0;  // pass_score * shot_score * turn_factor
  Vec2 aim_m;          // where to kick the ball: on the reception segment at the teammate
  double aim_half_width_rad = 0.0;  // half the open interval of the pass, seen from the ball
  Vec2 shot_target_m;               // where the teammate would send it in the goal mouth
  double pass_score = 0.0;
  double shot_score = 0.0;
  double turn_factor = 0.0;
  double angle_rad = 0.0;  // the deflection angle
  bool operator==(const DeflectionResult&) const = default;
};

// `obstacles`: the robots that can block the pass or the shot (not the kicker at the ball, not
// the teammate), inflated by the ball's radius. `previous_aim_m`: the aim chosen last frame for
// this teammate (aim hysteresis on the pass lane).
std::optional<DeflectionResult> deflection(Vec2 ball, Vec2 teammate, const Segment& goal,
                                           std::span<const Circle> obstacles,
                                           const DeflectionConfig& config = {},
                                           std::optional<Vec2> previous_aim_m = std::nullopt);

// The reception segment at `receiver` for a pass from `from`: across the pass, `half_width_m`
// to either side (also the pass tactic's target).
Segment reception_segment(Vec2 from, Vec2 receiver, double half_width_m);

}  // namespace stp::eval

// Where and when the ball, kept moving as it moves now, crosses a line, and how uncertain the
// crossing is: the interception Gaussian of the paper's line defense (section 4.3: "predicting
// the ball motion forward in time to where it crosses the defended line, and calculating the
// corresponding tracker uncertainty projected onto this line ... the faster the ball is kicked,
// the more certain its crossing point ... obstacles along the trajectory can also add
// substantial uncertainty").
//
// The ball decelerates at a constant rate along its direction (the rolling phase of the
// simulator's carpet model, DESIGN.md section 7; the short slide is ignored, which makes a
// fast ball look slightly faster than it is). Its position error at the crossing time t is
// dp + dv t, so the variance along the line's direction u is u^T (P + t^2 (V + q I)) u, with P
// and V the tracker's position and velocity covariances and q a model-noise floor so that the
// crossing is less certain the longer the ball takes even when the tracker claims certainty
// (as CMDragons' defend_line_intercept, which reads the tracker's covariance at the crossing
// time). Each obstacle whose disc the path passes through before the line multiplies the
// variance by a gain (a deflection can send the ball anywhere).
#pragma once

#include <optional>
#include <span>

#include "stp/eval/line_gaussian.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct CrossingConfig {
  double ball_decel_mps2 = 0.35;         // rolling deceleration (DESIGN.md section 7)
  double velocity_noise_std_mps = 0.1;   // model-noise floor on the velocity error
  double obstacle_variance_gain = 16.0;  // 4 times the standard deviation per obstacle in the way
  double min_speed_toward_mps = 1e-3;    // slower than this toward the line is not coming
  bool operator==(const CrossingConfig&) const = default;
};

struct BallCrossing {
  Vec2 point_m;               // where the ball's centre crosses the line
  double along_m = 0.0;       // of the crossing from line.a toward line.b, not clamped
  double time_s = 0.0;        // until the crossing
  double variance_m2 = 0.0;   // along the line
  int obstacles_in_path = 0;  // discs the path goes through before the line
  bool operator==(const BallCrossing&) const = default;
};

// nullopt when the ball moves away from (or along) the line, or stops before reaching it.
std::optional<BallCrossing> predict_crossing(const Segment& line, const BallState& ball,
                                             std::span<const Circle> obstacles,
                                             const CrossingConfig& config);

// The crossing as a Gaussian along the segment: its mean clamped to the segment, and its
// variance inflated by exp(excess^2 / variance) for a crossing beyond an end (that ball misses
// what the segment defends, so it matters less the further out it passes). nullopt when there
// is no crossing or the inflation overflows.
std::optional<LineGaussian> crossing_gaussian(const Segment& line, const BallState& ball,
                                              std::span<const Circle> obstacles,
                                              const CrossingConfig& config);

}  // namespace stp::eval

// The ball's process model: the simulator's two-phase carpet friction (DESIGN.md section 7).
// After a kick or a contact the ball slides, decelerating at slide_decel, until its speed
// falls to roll_ratio (5/7) of the speed it had when sliding started; then it rolls at
// roll_decel until it stops. The deceleration is opposite to the velocity, so the direction
// is kept and only the speed s changes: over dt the ball travels D(s) along its direction and
// ends at speed S(s). The tracker carries the phase (and the slide start speed) as a discrete
// estimate beside the Kalman state, and this model returns the Jacobian F of the step for the
// extended filter (paper, section 2.2.1).
#pragma once

#include "stp/tracking/kalman.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

enum class BallPhase { kSliding, kRolling };

struct BallPhaseEstimate {
  BallPhase phase = BallPhase::kRolling;
  double slide_start_speed_mps = 0.0;  // meaningful while sliding
  bool operator==(const BallPhaseEstimate&) const = default;
};

struct BallStep {
  Vec<4> x;  // x, y, vx, vy after the step
  Mat<4> F;  // d(x after) / d(x before), the phase held fixed
  BallPhaseEstimate phase;
};

// One step of dt seconds from state x = (x, y, vx, vy). When the ball comes to rest within
// the step, F is that of constant velocity: the clamped model's zero Jacobian would tell the
// filter that a resting ball can never move, and it would never learn that it does.
BallStep advance_ball(const Vec<4>& x, BallPhaseEstimate phase, double dt_s,
                      const BallFilterConfig& config);

}  // namespace stp::tracking

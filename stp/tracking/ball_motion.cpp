// The two-phase ball model and its Jacobian; see ball_motion.h.
//
// The speed is followed through at most two segments (sliding, then rolling), each ending
// either when the step's time runs out or at an event (the switch speed, or rest). Beside the
// speed s, the distance D and the time left, the derivatives of each with respect to the
// starting speed s0 are carried along (forward-mode differentiation), which gives
// dS/ds0 and dD/ds0 for the Jacobian without case analysis.
#include "stp/tracking/ball_motion.h"

#include <algorithm>
#include <cmath>

namespace stp::tracking {

namespace {

// Below this speed (m/s) the ball is at rest and has no direction.
constexpr double kRestSpeedMps = 1e-9;

// A value and its derivative with respect to the speed at the start of the step.
struct Dual {
  double v = 0.0;
  double d = 0.0;
};

struct SpeedRun {
  Dual speed;
  Dual distance;
  Dual time_left;
  bool stopped = false;
};

// Decelerates at `decel` until `event_speed` is reached or the time runs out.
void segment(SpeedRun& run, double decel, double event_speed) {
  const double to_event_s = (run.speed.v - event_speed) / decel;
  if (to_event_s >= run.time_left.v) {
    // The time runs out first: t = time left.
    const double t = run.time_left.v;
    const Dual s = run.speed;
    run.speed = {s.v - decel * t, s.d - decel * run.time_left.d};
    run.distance = {run.distance.v + s.v * t - 0.5 * decel * t * t,
                    run.distance.d + s.d * t + (s.v - decel * t) * run.time_left.d};
    run.time_left = {0.0, 0.0};
    return;
  }
  // The event comes first: t = (s - e) / decel depends on the starting speed.
  const double t = std::max(0.0, to_event_s);
  const Dual s = run.speed;
  run.distance = {run.distance.v + (s.v * s.v - event_speed * event_speed) / (2.0 * decel),
                  run.distance.d + s.v * s.d / decel};
  run.time_left = {run.time_left.v - t, run.time_left.d - s.d / decel};
  run.speed = {event_speed, 0.0};
}

Mat<4> constant_velocity_jacobian(double dt_s) {
  Mat<4> F = Mat<4>::Identity();
  F(0, 2) = dt_s;
  F(1, 3) = dt_s;
  return F;
}

}  // namespace

BallStep advance_ball(const Vec<4>& x, BallPhaseEstimate phase, double dt_s,
                      const BallFilterConfig& config) {
  const Eigen::Vector2d v = x.tail<2>();
  const double s0 = v.norm();
  BallStep out{x, constant_velocity_jacobian(dt_s), phase};
  if (s0 <= kRestSpeedMps) {
    out.x.tail<2>().setZero();
    return out;
  }

  SpeedRun run{{s0, 1.0}, {0.0, 0.0}, {dt_s, 0.0}};
  if (phase.phase == BallPhase::kSliding) {
    const double switch_speed = config.roll_ratio * phase.slide_start_speed_mps;
    if (s0 > switch_speed) segment(run, config.slide_decel_mps2, switch_speed);
    if (run.time_left.v > 0.0) out.phase = {BallPhase::kRolling, 0.0};
  }
  if (run.time_left.v > 0.0) {
    segment(run, config.roll_decel_mps2, 0.0);
    run.stopped = run.speed.v <= kRestSpeedMps;
  }

  const Eigen::Vector2d dir = v / s0;
  out.x.head<2>() += dir * run.distance.v;
  out.x.tail<2>() = dir * run.speed.v;
  if (run.stopped) return out;

  // d(dir * f(s0)) / dv = f'(s0) dir dir' + f(s0) / s0 (I - dir dir').
  const Eigen::Matrix2d along = dir * dir.transpose();
  const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - along;
  out.F.block<2, 2>(0, 2) = run.distance.d * along + (run.distance.v / s0) * across;
  out.F.block<2, 2>(2, 2) = run.speed.d * along + (run.speed.v / s0) * across;
  return out;
}

}  // namespace stp::tracking

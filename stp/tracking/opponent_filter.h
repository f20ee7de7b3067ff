// The Kalman filter of one opponent robot (paper, section 2.2.1): state x, y and velocity,
// measured x and y from the centre marker (an opponent's orientation cannot be read, its
// pattern being unknown). Constant velocity with white-acceleration noise: the model is linear,
// so the extended filter is here the plain one, discretised per frame.
#pragma once

#include <cmath>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/tracking/kalman.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

class OpponentFilter {
 public:
  OpponentFilter() = default;
  // A new track at rest where it was first seen.
  OpponentFilter(const OpponentTrackerConfig& config, sim::wire::Time t, sim::wire::Vec2 pos_m);

  sim::wire::Time time() const { return time_; }
  sim::wire::Vec2 pos_m() const { return {x_(0), x_(1)}; }
  sim::wire::Vec2 vel_mps() const { return {x_(2), x_(3)}; }
  double pos_std_m() const { return std::sqrt(0.5 * (P_(0, 0) + P_(1, 1))); }

  // To time t (no-op for earlier times).
  void predict(sim::wire::Time t, const OpponentTrackerConfig& config, sim::wire::TickRate rate);
  void correct(sim::wire::Vec2 z, const OpponentTrackerConfig& config);

 private:
  Vec<4> x_ = Vec<4>::Zero();
  Mat<4> P_ = Mat<4>::Identity();
  sim::wire::Time time_;
};

}  // namespace stp::tracking

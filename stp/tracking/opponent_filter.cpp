// The opponent robot filter; see opponent_filter.h.
#include "stp/tracking/opponent_filter.h"

namespace stp::tracking {

OpponentFilter::OpponentFilter(const OpponentTrackerConfig& config, sim::wire::Time t,
                               sim::wire::Vec2 pos_m)
    : time_(t) {
  x_ << pos_m.x, pos_m.y, 0.0, 0.0;
  const double p = config.position_std_m * config.position_std_m;
  const double v = config.initial_velocity_std_mps * config.initial_velocity_std_mps;
  P_ = Vec<4>(p, p, v, v).asDiagonal();
}

void OpponentFilter::predict(sim::wire::Time t, const OpponentTrackerConfig& config,
                             sim::wire::TickRate rate) {
  if (t <= time_) return;
  const double dt = rate.seconds(t - time_);
  x_.head<2>() += dt * x_.tail<2>();
  propagate_constant_velocity<4>(P_, dt);
  add_white_accel_noise<4>(P_, 0, 2, config.accel_noise_m2ps3, dt);
  add_white_accel_noise<4>(P_, 1, 3, config.accel_noise_m2ps3, dt);
  time_ = t;
}

void OpponentFilter::correct(sim::wire::Vec2 z, const OpponentTrackerConfig& config) {
  const double r = config.position_std_m * config.position_std_m;
  const Innovation<2> inn =
      innovation<4, 2>(P_, Vec<2>(z.x - x_(0), z.y - x_(1)), Mat<2>(Vec<2>(r, r).asDiagonal()));
  stp::tracking::correct<4, 2>(x_, P_, inn);
}

}  // namespace stp::tracking

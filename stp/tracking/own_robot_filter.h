// The extended Kalman filter of one of the team's own robots (paper, section 2.2.1): state
// x, y, theta and their rates, measured x, y and theta from the robot's marker pattern. The
// team knows the velocity commands it sent (paper, section 2.2.4), so the prediction runs the
// robot's servo model at the physics tick (velocity moves toward the commanded one, turned
// into the world frame by the heading, at up to max_accel) from the time each command reaches
// the robot. The covariance uses the constant-velocity Jacobian: with a command known the
// velocity is in truth pulled toward it, so this overstates the velocity uncertainty a little,
// which is the safe side. Without commands the model is constant velocity.
#pragma once

#include <optional>

#include "sim/wire/radio_packet.h"
#include "sim/wire/time.h"
#include "stp/tracking/command_history.h"
#include "stp/tracking/kalman.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

struct PoseMeasurement {
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

class OwnRobotFilter {
 public:
  OwnRobotFilter(const OwnRobotFilterConfig& config, sim::wire::TickRate rate);

  bool valid() const { return valid_; }
  // A command sent at `sent`; returns false when it is older than the last one kept.
  bool record_command(const sim::wire::RadioPacket& packet, sim::wire::Time sent);
  // One frame captured at t, with this robot's detection or without it.
  void update(sim::wire::Time t, const std::optional<PoseMeasurement>& z,
              TrackingDiagnostics& diagnostics);
  // The prediction at `now`; the filter is not changed. Times before the filter's own give
  // its current estimate.
  OwnRobotBelief belief(int id, sim::wire::Time now) const;

 private:
  struct State {
    Vec<6> x;  // x, y, theta, vx, vy, omega (world frame)
    Mat<6> P;
    sim::wire::Time time;
  };

  State propagate(State s, sim::wire::Time to) const;
  void advance_mean(Vec<6>& x, sim::wire::Time from, sim::wire::Time to) const;
  void servo_ticks(Vec<6>& x, const TimedCommand* command, std::int64_t ticks) const;
  void initialise(sim::wire::Time t, const PoseMeasurement& z);

  OwnRobotFilterConfig config_;
  sim::wire::TickRate rate_;
  std::int64_t latency_ticks_;
  std::int64_t timeout_ticks_;
  CommandHistory history_;
  State state_{};
  bool valid_ = false;
  bool seen_ = false;
  sim::wire::Time last_seen_;
  int outliers_ = 0;
};

}  // namespace stp::tracking

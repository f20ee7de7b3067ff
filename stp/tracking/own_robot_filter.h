// The extended Kalman filter of one of the team's own robots (paper, section 2.2.1): state
// x, y, theta and their rates, measured x, y and theta from the robot's marker pattern. The
// team knows the velocity commands it sent (paper, section 2.2.4), so the prediction runs the
// robot's servo model at the physics tick (velocity moves toward the commanded one, turned
// into the world frame by the heading, at up to max_accel) from the time each command reaches
// the robot, against the walls (robot_walls.h). The covariance uses the constant-velocity
// Jacobian: with a command known the velocity is in truth pulled toward it, so this overstates
// the velocity uncertainty a little, which is the safe side. Without commands the model is
// constant velocity.
//
// Contact. A robot held by another robot, pushed, or spun by a contact does not do what it was
// told, and a servo model predicts it through the latency by its commanded speed: 25 mm off at
// 0.7 m/s, each frame, for as long as the contact lasts. So the filter keeps two motion models
// and judges them on what the belief is used for, a prediction over about the latency: at each
// frame the posterior of a frame at least model_check_horizon_s back is predicted to the new
// measurement by the commanded model and by a free one (constant velocity, the walls kept),
// and their smoothed squared errors are compared. While the commanded model is clearly worse
// (disturbed_ratio, above a floor of a few measurement sigmas) the robot is `disturbed`: the
// filter predicts with the free model and its larger process noise, so the measurements and the
// observed velocity rule; it returns to the commanded model once that predicts as well again.
// Translation and rotation are judged apart, each on its own part of the error (the position;
// the heading), each with its own floor: a robot held or pushed is mostly still turning as told,
// and the commands in flight are what keeps the heading's control loop stable through the latency
// (predicted by the observed turn rate alone, a robot pressing against another overshot its
// turns each frame and rolled the ball between them off the dribbler). A pushed robot's turn
// keeps its commanded mean but gets the free model's process noise: the contact torques it.
// With no command in force over the check both models coast: nothing is judged, and the robot
// is not disturbed (a switch would only reset the velocity a spinning robot was tracked with).
// A measurement farther than push_max_m from the prediction is no push: the outlier gate and
// the reset for a robot moved by hand stay as they were.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "sim/wire/field_geometry.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/time.h"
#include "stp/tracking/command_history.h"
#include "stp/tracking/kalman.h"
#include "stp/tracking/robot_walls.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

struct PoseMeasurement {
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;
};

class OwnRobotFilter {
 public:
  // `field` gives the walls (the default is DESIGN.md's 2004 field), `body` the robot's shape
  // against them.
  OwnRobotFilter(const OwnRobotFilterConfig& config, sim::wire::TickRate rate,
                 const sim::wire::FieldGeometry& field = {}, const BodyGeometry& body = {});

  bool valid() const { return valid_; }
  // A command sent at `sent`; returns false when it is older than the last one kept.
  bool record_command(const sim::wire::RadioPacket& packet, sim::wire::Time sent);
  // One frame captured at t, with this robot's detection or without it.
  void update(sim::wire::Time t, const std::optional<PoseMeasurement>& z,
              TrackingDiagnostics& diagnostics);
  // The prediction at `now`; the filter is not changed. Times before the filter's own give
  // its current estimate.
  OwnRobotBelief belief(int id, sim::wire::Time now) const;
  // The robot's motion disagrees with its commands (held, pushed, spun): the free model rules
  // its translation (pushed), its rotation (spun), or both.
  bool pushed() const { return linear_.disturbed; }
  bool spun() const { return angular_.disturbed; }
  bool disturbed() const { return pushed() || spun(); }

 private:
  struct State {
    Vec<6> x;  // x, y, theta, vx, vy, omega (world frame)
    Mat<6> P;
    sim::wire::Time time;
  };

  // A posterior mean kept for judging the motion models.
  struct PastMean {
    Vec<6> x;
    sim::wire::Time time;
  };
  static constexpr std::size_t kPastMeans = 8;

  // One channel's judgement of its motion models: translation or rotation.
  struct Channel {
    double commanded_error2 = 0.0;  // smoothed squared prediction errors (m^2 or rad^2)
    double free_error2 = 0.0;
    bool disturbed = false;
  };
  // Which channels move by the free model instead of the servo's.
  struct FreeChannels {
    bool linear = false;
    bool angular = false;
  };

  State propagate(State s, sim::wire::Time to) const;
  void advance_mean(Vec<6>& x, sim::wire::Time from, sim::wire::Time to, FreeChannels free) const;
  void coast(Vec<6>& x, sim::wire::Time from, sim::wire::Time to) const;
  void servo_ticks(Vec<6>& x, const TimedCommand* command, std::int64_t ticks,
                   FreeChannels free) const;
  void initialise(sim::wire::Time t, const PoseMeasurement& z);
  void judge_models(sim::wire::Time t, const PoseMeasurement& z);
  void judge(Channel& c, double commanded_error2, double free_error2, double floor,
             std::span<const int> rates, double rate_var);
  void remember(sim::wire::Time t);

  OwnRobotFilterConfig config_;
  sim::wire::TickRate rate_;
  std::int64_t latency_ticks_;
  std::int64_t timeout_ticks_;
  RobotWalls walls_;
  CommandHistory history_;
  State state_{};
  bool valid_ = false;
  bool seen_ = false;
  sim::wire::Time last_seen_;
  int outliers_ = 0;
  std::array<PastMean, kPastMeans> past_{};  // ring of the last posteriors, newest at past_next_-1
  std::size_t past_next_ = 0;
  std::size_t past_count_ = 0;
  Channel linear_;
  Channel angular_;
};

}  // namespace stp::tracking

// The ball's extended Kalman filter (paper, section 2.2.1), state x, y, vx, vy, with the
// simulator's two-phase friction as its process model (ball_motion.h), the field's walls
// (ball_walls.h) and a discrete phase estimate beside it:
//   - a newly seen ball is taken to be rolling (a ball that has been on the field for a while);
//   - a kick, bounce or release restarts sliding. The kick falls between two frames, so the
//     speed at which sliding started is re-estimated at each update while sliding: it is the
//     current speed s plus slide_decel * tau, tau the time since the kick. When the ball was
//     slow shortly before the kick (on a dribbler, at rest) it left from where it was last seen
//     slow, and the distance d it has covered since gives tau = (sqrt(s^2 + 2 a d) - s) / a;
//     otherwise the kick is taken half-way between the two frames. A bounce off a wall is
//     predicted, and sliding restarts at its moment. When the estimate switches to rolling,
//     its speed uncertainty grows by switch_speed_std_mps, the switch's timing being an
//     estimate;
//   - near a robot the process noise is larger (pushes, dribbling).
// A detection's noise grows with the part of the ball that was hidden (its confidence, the
// visible fraction: stp/vision/ball_finder.h), as the centroid of a sliver is off centre.
// Measurements are gated on their Mahalanobis distance. A measurement outside the gate resets
// the filter at once when the ball was near a robot or held on a dribbler (a kick: it leaves
// faster than any filter could follow; near a robot, the difference velocity is believed when
// a kick or a bounce off one of the robots there explains it) or had been lost; away from
// robots a far sighting is trusted only when the next frame's agrees with it (a stray orange
// blob is not believed). After a reset the velocity is the difference of the last two
// sightings (for a ball kicked off a dribbler: of the sighting and the dribbler point at the
// previous frame, when a kick explains it: at most max_kick_speed_mps faster than the robot,
// away from its front within kick_cone_rad; otherwise the ball was beside the robot, not on
// its bar).
//
// Physics bounds every velocity (BallFilterConfig::max_speed_mps): a sighting that implies a
// faster ball, by a reset's difference or by a correction, is a ball the referee has placed
// elsewhere (every restart, after every goal) or an estimate that was wrong, such as a ball
// believed on a dribbler that was in fact beside it. The filter then starts again at the
// sighting, at rest, as for a newly seen ball.
//
// Missing data: an unseen ball keeps its prediction with growing covariance. A ball seen less
// than lost_s ago within dribbler_capture_m of a robot's dribbler point and then unseen is on
// that robot's dribbler (paper, section 6.3): it follows the point front_distance + ball
// radius ahead of the robot along its heading until it is seen again. Opponents have no known
// heading; their dribbler point is taken toward where the ball was last seen, and kept at that
// bearing from the robot.
#pragma once

#include <optional>
#include <span>

#include "sim/wire/detection_frame.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/tracking/ball_motion.h"
#include "stp/tracking/ball_walls.h"
#include "stp/tracking/kalman.h"
#include "stp/tracking/robots_view.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

class BallFilter {
 public:
  // Without walls the ball rolls on an unbounded carpet.
  BallFilter(const BallFilterConfig& config, const BodyGeometry& body, sim::wire::TickRate rate,
             std::optional<BallWalls> walls = std::nullopt);

  bool valid() const { return valid_; }
  BallPhaseEstimate phase() const { return state_.phase; }
  // One frame captured at t: the ball detections of that frame, best first (all finite), and
  // the robots as believed at t.
  void update(sim::wire::Time t, std::span<const sim::wire::BallDetection> candidates,
              const RobotsView& robots, TrackingDiagnostics& diagnostics);
  // The prediction at `now` with the robots as believed at `now`; the filter is not changed.
  BallBelief belief(sim::wire::Time now, const RobotsView& robots) const;

 private:
  struct State {
    Vec<4> x = Vec<4>::Zero();  // x, y, vx, vy
    Mat<4> P = Mat<4>::Identity();
    BallPhaseEstimate phase;
    sim::wire::Time time;
    std::optional<double> bounce_s;  // the last wall bounce predicted (seconds)
  };
  struct Sighting {
    sim::wire::Vec2 pos_m;
    sim::wire::Time time;
  };
  struct Holder {
    RobotRef who;
    sim::wire::Vec2 bearing;  // opponents: unit vector from the robot to the ball
  };

  State propagate(State s, sim::wire::Time to, const RobotsView& robots) const;
  void hold(State& s, const ViewedRobot& robot) const;
  bool near_robot(sim::wire::Vec2 pos_m, const RobotsView& robots) const;
  sim::wire::Vec2 dribbler_point(const ViewedRobot& robot, sim::wire::Vec2 bearing) const;

  void acquire(sim::wire::Time t, sim::wire::Vec2 z, double confidence);
  void accept(sim::wire::Time t, sim::wire::Vec2 z, double confidence, const Innovation<2>& inn,
              const RobotsView& robots, TrackingDiagnostics& diagnostics);
  void reject(sim::wire::Time t, const sim::wire::BallDetection& z, const RobotsView& robots,
              TrackingDiagnostics& diagnostics);
  void reset(sim::wire::Time t, sim::wire::Vec2 z, double confidence,
             const std::optional<Sighting>& previous);
  std::optional<Sighting> kicked_from(const ViewedRobot& robot, sim::wire::Time t,
                                      sim::wire::Vec2 z) const;
  bool explained_by_contact(sim::wire::Time t, sim::wire::Vec2 z, const RobotsView& robots) const;
  void restart_at_rest(sim::wire::Time t, sim::wire::Vec2 z, double confidence);
  std::optional<Sighting> recent_rest(sim::wire::Time t) const;
  void try_hold(sim::wire::Time t, const RobotsView& robots);
  void mark_seen(sim::wire::Time t, sim::wire::Vec2 z);
  void restart_sliding(double event_s, const std::optional<Sighting>& origin);
  void refine_slide();
  Innovation<2> innovation_of(sim::wire::Vec2 z, double confidence) const;
  Mat<2> measurement_noise(double confidence) const;

  BallFilterConfig config_;
  BodyGeometry body_;
  sim::wire::TickRate rate_;
  std::optional<BallWalls> walls_;
  State state_;
  bool valid_ = false;
  bool seen_ = false;
  sim::wire::Time last_seen_;
  Vec<4> last_seen_x_ = Vec<4>::Zero();    // the estimate just after the last sighting
  std::optional<Sighting> last_sighting_;  // the last accepted measurement
  std::optional<Sighting> pending_;        // a far sighting waiting for confirmation
  std::optional<Holder> holder_;
  double slide_event_s_ = 0.0;             // estimated time of the last kick or contact
  sim::wire::Time previous_frame_;         // the frame before the one being incorporated
  std::optional<Sighting> rest_sighting_;  // the last sighting of a slow ball
  std::optional<Sighting> kick_origin_;    // where the last kick from rest started
};

}  // namespace stp::tracking

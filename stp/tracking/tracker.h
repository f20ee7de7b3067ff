// The team's tracking module (paper, section 2.2.1 and Fig. 2): independent Kalman filters for
// the ball, each own robot and each opponent track, fed by vision's detections and predicting
// forward through the latency so that the team acts on the present.
//
//   update(frame)   incorporates a frame at its capture time, in this order: own robots
//                   (measured by id), opponents (associated without ids), then the ball, which
//                   needs all robots at that time (near-robot noise, kicks, dribbler).
//   record_command  the team's own radio packets: own-robot prediction runs the servo on them.
//   belief(now)     every object predicted to `now` on copies of the filter states: asking
//                   never changes what the next frame sees, and any `now` may be asked.
//
// Frames must come in capture order; one that is not newer than the last incorporated (late,
// out of order or repeated) is ignored and counted, as are non-finite detections, unknown ids
// and overflows. Nothing throws and nothing allocates per frame except the belief's vectors.
// No randomness, no clock, no unordered containers: the same frames give the same beliefs.
#pragma once

#include <array>
#include <optional>

#include "sim/wire/detection_frame.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/time.h"
#include "stp/tracking/ball_filter.h"
#include "stp/tracking/opponent_tracker.h"
#include "stp/tracking/own_robot_filter.h"
#include "stp/tracking/robots_view.h"
#include "stp/tracking/tracked_world.h"
#include "stp/tracking/tracking_config.h"

namespace stp::tracking {

enum class UpdateStatus { kIncorporated, kStale };

class Tracker {
 public:
  // The config must pass validate(); `rate` converts the frames' tick times to seconds. The
  // ball bounces off the walls of `field` (the default is DESIGN.md's 2004 field).
  Tracker(const TrackerConfig& config, sim::wire::TickRate rate,
          const sim::wire::FieldGeometry& field = {});

  UpdateStatus update(const sim::wire::DetectionFrame& frame);
  // A packet the team sent at `sent` (to robot packet.robot_id). Returns false, ignoring it,
  // for an unknown id, a non-finite velocity or a command older than one already recorded.
  bool record_command(const sim::wire::RadioPacket& packet, sim::wire::Time sent);
  // All objects predicted to `now` (world frame). Before the last capture time the filters'
  // own estimates (at that capture time) are returned.
  TrackedWorld belief(sim::wire::Time now) const;

  std::optional<sim::wire::Time> last_capture() const { return last_capture_; }
  const TrackingDiagnostics& diagnostics() const { return diagnostics_; }
  const TrackerConfig& config() const { return config_; }

 private:
  void update_own(const sim::wire::DetectionFrame& frame);
  void update_opponents(const sim::wire::DetectionFrame& frame);
  void update_ball(const sim::wire::DetectionFrame& frame);
  // Every robot predicted to `t`, as beliefs and as the ball filter's view of them.
  struct Robots {
    std::array<OwnRobotBelief, kMaxOwnRobots> own;
    int own_count = 0;
    OpponentBeliefs opponents;
    RobotsView view;
  };
  Robots robots_at(sim::wire::Time t) const;

  TrackerConfig config_;
  sim::wire::TickRate rate_;
  std::array<OwnRobotFilter, kMaxOwnRobots> own_;
  OpponentTracker opponents_;
  BallFilter ball_;
  std::optional<sim::wire::Time> last_capture_;
  TrackingDiagnostics diagnostics_;
};

}  // namespace stp::tracking

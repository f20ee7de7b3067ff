// What tracking hands to the world model (paper, section 2.2.1 and Fig. 2): the estimated
// state of all eleven objects at one instant, with velocities, in the world frame (the team
// turns it into its own frame elsewhere, DESIGN.md section 5). Plain copyable values without
// pointers; a robot is named by side and number, never by reference.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace stp::tracking {

enum class Side { kOwn, kOpponent };

// An own robot by its pattern id, or an opponent by its track id.
struct RobotRef {
  Side side = Side::kOwn;
  int id = 0;
  bool operator==(const RobotRef&) const = default;
};

// A symmetric 2 x 2 covariance.
struct Cov2 {
  double xx = 0.0;
  double xy = 0.0;
  double yy = 0.0;
  bool operator==(const Cov2&) const = default;
};

struct BallBelief {
  bool valid = false;  // the ball has been seen at least once
  sim::wire::Vec2 pos_m;
  sim::wire::Vec2 vel_mps;
  Cov2 pos_cov_m2;
  Cov2 vel_cov_m2ps2;
  bool seen = false;   // a detection was used in the last incorporated frame
  double age_s = 0.0;  // from the last time it was seen to the belief's time
  // Unseen and believed held on this robot's dribbler (paper, section 6.3).
  std::optional<RobotRef> on_dribbler_of;
  bool operator==(const BallBelief&) const = default;
};

struct OwnRobotBelief {
  int id = 0;
  sim::wire::Vec2 pos_m;
  double theta_rad = 0.0;  // heading of the kicker, counter-clockwise from +x, in (-pi, pi]
  sim::wire::Vec2 vel_mps;
  double omega_radps = 0.0;
  double pos_std_m = 0.0;  // sqrt of the mean of the x and y variances
  double theta_std_rad = 0.0;
  bool seen = false;
  double age_s = 0.0;
  bool operator==(const OwnRobotBelief&) const = default;
};

struct OpponentBelief {
  int track_id = 0;  // stable while the track lives; never reused
  sim::wire::Vec2 pos_m;
  sim::wire::Vec2 vel_mps;
  double pos_std_m = 0.0;
  bool seen = false;
  double age_s = 0.0;
  bool operator==(const OpponentBelief&) const = default;
};

// Bad input is data, not a crash (STYLE.md, MuJoCo): everything ignored is counted here.
struct TrackingDiagnostics {
  std::int64_t frames = 0;               // frames incorporated
  std::int64_t stale_frames = 0;         // not newer than the last incorporated frame: ignored
  std::int64_t nan_detections = 0;       // a non-finite position or angle: ignored
  std::int64_t unknown_ids = 0;          // own detection without a usable id or orientation
  std::int64_t duplicate_ids = 0;        // a second detection of an own id in one frame
  std::int64_t overflow_detections = 0;  // more detections than the fixed capacities
  std::int64_t rejected_commands = 0;    // bad id, non-finite or older than the last one
  std::int64_t ball_outliers = 0;        // ball detections outside the gate
  std::int64_t ball_resets = 0;          // kicks, bounces and reappearances
  std::int64_t robot_outliers = 0;
  std::int64_t robot_resets = 0;
  std::int64_t opponent_tracks_created = 0;  // confirmed tracks
  std::int64_t opponent_tracks_deleted = 0;
  bool operator==(const TrackingDiagnostics&) const = default;
};

struct TrackedWorld {
  sim::wire::Time time;                         // the instant the belief is predicted to
  std::optional<sim::wire::Time> last_capture;  // capture time of the last incorporated frame
  BallBelief ball;
  std::vector<OwnRobotBelief> own;        // by id
  std::vector<OpponentBelief> opponents;  // confirmed tracks, by track id
  TrackingDiagnostics diagnostics;
  bool operator==(const TrackedWorld&) const = default;
};

}  // namespace stp::tracking

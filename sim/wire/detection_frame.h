// What a team's vision reports for one camera frame (paper, section 2.2.1), in the world
// frame, metres. It is produced inside a team by stp/vision from pixels, or, in the reduced
// "detections" perception mode, by the arena from ground truth with Gaussian noise; both feed
// the same tracking (stp/tracking).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace sim::wire {

struct BallDetection {
  Vec2 pos_m;
  double confidence = 1.0;  // 0..1
  bool operator==(const BallDetection&) const = default;
};

struct RobotDetection {
  std::optional<int> id;  // own robots only
  Vec2 pos_m;
  std::optional<double> theta_rad;  // own robots only
  double confidence = 1.0;          // 0..1
  double fit_error = 0.0;           // pattern fit residual (metres), own robots only
  bool operator==(const RobotDetection&) const = default;
};

struct DetectionFrame {
  Time capture_time;
  std::int64_t sequence = 0;
  std::vector<BallDetection> balls;       // best first
  std::vector<RobotDetection> own;        // identified robots of the team, by id
  std::vector<RobotDetection> opponents;  // centre markers of the other colour
  bool operator==(const DetectionFrame&) const = default;
};

}  // namespace sim::wire

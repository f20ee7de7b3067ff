// The reduced perception mode ("perception": "detections"): instead of rendering pixels for a
// team's vision, the camera reports what a good vision system would, straight from ground
// truth: the ball, the team's own robots with id and heading, the opponents by position only,
// each with Gaussian noise (defaults: ball 1.4 mm, robots 1.3 mm and 0.01 rad, the spread of
// good 2004-era vision). Frames are dropped at the same rate as the pixel camera's, and the
// ball is hidden when the camera's line of sight to it passes through a robot or its dribbler
// housing, as in the rendered image. The team's tracking gets the same DetectionFrame either
// way. For very large tournaments: it skips rendering and vision altogether.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>

#include "sim/ball.h"
#include "sim/camera_config.h"
#include "sim/robot.h"
#include "sim/truth.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/detection_frame.h"
#include "sim/wire/random_stream.h"

namespace sim {

struct DetectionNoise {
  double ball_sigma_m = 0.0014;
  double robot_sigma_m = 0.0013;
  double robot_theta_sigma_rad = 0.01;
  bool operator==(const DetectionNoise&) const = default;
};

class DetectionCamera {
 public:
  DetectionCamera(const CameraConfig& camera, const DetectionNoise& noise, const RobotConfig& robot,
                  const BallConfig& ball, wire::TeamColour team, wire::RandomStream stream);

  // The detections of a frame captured now, or nothing when the frame is dropped.
  std::optional<wire::DetectionFrame> capture(const WorldTruth& truth, std::int64_t sequence);
  // The camera knocked from `calibrated` (the pose the team's detections are made for) to
  // `actual` (a camera bump fault): from now on each position is where the team's old model
  // puts the pixel that the moved camera sees it at.
  void move_to(const wire::CameraModel& calibrated, const wire::CameraModel& actual);
  // True when the camera cannot see the ball because a robot is in the way.
  bool ball_hidden(const WorldTruth& truth) const;

 private:
  wire::Vec2 noisy(wire::Vec2 p, double sigma);
  // Where the team's model puts point `p` at height `z_m` (itself while the camera is unmoved).
  wire::Vec2 apparent(wire::Vec2 p, double z_m) const;

  CameraConfig camera_;
  DetectionNoise noise_;
  RobotConfig robot_;
  BallConfig ball_;
  wire::TeamColour team_;
  wire::RandomStream stream_;
  std::optional<std::pair<wire::CameraModel, wire::CameraModel>> moved_;  // calibrated, actual
};

}  // namespace sim

// Detections straight from ground truth; see detection_camera.h.
#include "sim/detection_camera.h"

#include "sim/wire/angle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {

DetectionCamera::DetectionCamera(const CameraConfig& camera, const DetectionNoise& noise,
                                 const RobotConfig& robot, const BallConfig& ball,
                                 wire::TeamColour team, wire::RandomStream stream)
    : camera_(camera), noise_(noise), robot_(robot), ball_(ball), team_(team), stream_(stream) {}

wire::Vec2 DetectionCamera::noisy(wire::Vec2 p, double sigma) {
  const double dx = stream_.normal(0.0, sigma);
  const double dy = stream_.normal(0.0, sigma);
  return {p.x + dx, p.y + dy};
}

void DetectionCamera::move_to(const wire::CameraModel& calibrated,
                              const wire::CameraModel& actual) {
  moved_.emplace(calibrated, actual);
}

wire::Vec2 DetectionCamera::apparent(wire::Vec2 p, double z_m) const {
  if (!moved_) return p;
  const std::optional<wire::PixelPoint> px = moved_->second.project({p.x, p.y, z_m});
  if (!px) return p;
  return moved_->first.unproject(*px, z_m).value_or(p);
}

// The ball is hidden when most of it is behind a robot: the rays from the camera to the ball's
// centre and to its top both pass through a robot's body (a cylinder cut by the flat front,
// up to the robot's height) or its dribbler housing (a box over the front), which is what
// leaves too little of the rendered ball for the vision's size filter.
bool DetectionCamera::ball_hidden(const WorldTruth& truth) const {
  const wire::Vec3 eye = camera_.models[wire::index(team_)].position_m;
  const double r = ball_.radius_m, f = robot_.front_distance_m;
  auto inside = [&](const RobotTruth& robot, wire::Vec3 p) {
    const wire::Vec2 local = (wire::Vec2{p.x, p.y} - robot.pos_m).rotated(-robot.theta_rad);
    const bool body = p.z <= robot_.height_m && local.norm() <= robot_.radius_m && local.x <= f;
    const bool housing = p.z >= robot_.housing_bottom_m && p.z <= robot_.housing_top_m &&
                         local.x >= f && local.x <= f + robot_.housing_length_m &&
                         std::abs(local.y) <= robot_.front_half_width_m();
    return body || housing;
  };
  // Samples along the ray up to the robot height: the ray is nearly vertical, so a few
  // centimetres between samples find any crossing of a 35 mm housing or a 150 mm body.
  auto blocked = [&](wire::Vec3 target) {
    constexpr int kSamples = 16;
    for (int k = 1; k <= kSamples; ++k) {
      const double z = target.z + (robot_.height_m - target.z) * k / kSamples;
      const double t = (z - target.z) / (eye.z - target.z);
      const wire::Vec3 p = target + (eye - target) * t;
      for (const RobotTruth& robot : truth.robots) {
        if (inside(robot, p)) return true;
      }
    }
    return false;
  };
  const wire::Vec2 b = truth.ball.pos_m;
  return blocked({b.x, b.y, r}) && blocked({b.x, b.y, 2 * r});
}

std::optional<wire::DetectionFrame> DetectionCamera::capture(const WorldTruth& truth,
                                                             std::int64_t sequence) {
  if (stream_.bernoulli(camera_.drop_rate)) return std::nullopt;
  wire::DetectionFrame d;
  d.capture_time = truth.now;
  d.sequence = sequence;
  if (!ball_hidden(truth)) {
    const wire::Vec2 ball = apparent(truth.ball.pos_m, ball_.radius_m);
    d.balls.push_back({noisy(ball, noise_.ball_sigma_m), 1.0});
  }
  for (const RobotTruth& r : truth.robots) {
    const wire::Vec2 centre = apparent(r.pos_m, robot_.height_m);
    const wire::Vec2 pos = noisy(centre, noise_.robot_sigma_m);
    if (r.team == team_) {
      // The heading the team's model gives: that of a point on the top ahead of the centre.
      const wire::Vec2 ahead =
          apparent(r.pos_m + wire::Vec2{0.05, 0.0}.rotated(r.theta_rad), robot_.height_m);
      const double seen_theta =
          moved_ ? std::atan2(ahead.y - centre.y, ahead.x - centre.x) : r.theta_rad;
      const double theta =
          wire::wrap_angle(seen_theta + stream_.normal(0.0, noise_.robot_theta_sigma_rad));
      d.own.push_back({r.id, pos, theta, 1.0, 0.0});
    } else {
      d.opponents.push_back({std::nullopt, pos, std::nullopt, 1.0, 0.0});
    }
  }
  std::sort(d.own.begin(), d.own.end(), [](const auto& a, const auto& b) { return *a.id < *b.id; });
  return d;
}

}  // namespace sim

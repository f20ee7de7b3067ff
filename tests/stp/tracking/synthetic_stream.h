// Ground truth and noisy detections for the tracking tests and benchmark. The truth follows the
// simulator's own kinematics tick by tick, written out again here so that the tests judge the
// tracker against the simulator's model rather than against the tracker's: the ball as
// sim/ball.cpp moves it (Box2D integrates the position with the velocity, then the two-phase
// carpet friction acts on the velocity), robots as sim/robot.cpp's servo drives them. Camera
// noise is drawn from a named RandomStream (DESIGN.md section 4), never rand().
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "sim/wire/detection_frame.h"
#include "sim/wire/field_geometry.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace stp::tracking::testing {

using sim::wire::Time;
using sim::wire::Vec2;

inline constexpr sim::wire::TickRate kRate{240};
inline constexpr std::int64_t kFrameTicks = 8;  // 30 Hz camera at 240 Hz physics
inline constexpr double kTickS = 1.0 / 240.0;

// The truth here has no walls; a tracker judged against it over long runs gets a field far
// larger than the motion, so that its walls (stp/tracking/ball_walls.h) never come into play.
inline constexpr sim::wire::FieldGeometry kOpenField{.length_m = 20.0, .width_m = 20.0};

// The simulator's ball: sim/ball.cpp, Ball::after_step, with Box2D's position integration.
struct TruthBall {
  enum class Phase { kStopped, kSliding, kRolling };
  Vec2 pos_m;
  Vec2 vel_mps;
  Phase phase = Phase::kStopped;
  double slide_start_mps = 0.0;
  double slide_decel = 3.6;
  double roll_decel = 0.35;
  double roll_ratio = 5.0 / 7.0;

  // A kick or a contact: sliding starts again from the new speed.
  void kick(Vec2 vel) {
    vel_mps = vel;
    slide_start_mps = vel.norm();
    phase = slide_start_mps > 0.0 ? Phase::kSliding : Phase::kStopped;
  }
  // Already rolling (a ball that has been moving for a while).
  void roll(Vec2 vel) {
    vel_mps = vel;
    phase = vel.norm() > 0.0 ? Phase::kRolling : Phase::kStopped;
  }
  void tick() {
    pos_m += vel_mps * kTickS;  // Box2D: the position integrates the current velocity
    const double speed = vel_mps.norm();
    if (phase == Phase::kStopped || speed == 0.0) {
      phase = Phase::kStopped;
      vel_mps = {};
      return;
    }
    const double decel = phase == Phase::kSliding ? slide_decel : roll_decel;
    double new_speed = speed - decel * kTickS;
    const double roll_speed = roll_ratio * slide_start_mps;
    if (phase == Phase::kSliding && new_speed <= roll_speed) {
      const double rolling_s = kTickS - std::max(0.0, speed - roll_speed) / decel;
      new_speed = std::min(speed, roll_speed) - roll_decel * rolling_s;
      phase = Phase::kRolling;
    }
    if (new_speed <= 0.0) {
      phase = Phase::kStopped;
      new_speed = 0.0;
    }
    vel_mps = vel_mps * (new_speed / speed);
  }
  // Where a ball left alone now comes to rest.
  Vec2 stop_point() const {
    TruthBall b = *this;
    for (int i = 0; i < 240 * 60 && b.phase != Phase::kStopped; ++i) b.tick();
    return b.pos_m;
  }
};

// A robot as sim/robot.cpp moves it: the servo pulls the velocity toward the command (robot
// frame, turned by the heading) at up to max_accel, then Box2D integrates the pose.
struct TruthRobot {
  Vec2 pos_m;
  double theta_rad = 0.0;
  Vec2 vel_mps;
  double omega_radps = 0.0;

  void servo_tick(Vec2 cmd_robot_mps, double cmd_omega_radps) {
    constexpr double kMaxSpeed = 2.0, kMaxAccel = 3.0, kMaxOmega = 10.0, kMaxAlpha = 40.0;
    Vec2 wanted = cmd_robot_mps.rotated(theta_rad);
    if (wanted.norm() > kMaxSpeed) wanted = wanted * (kMaxSpeed / wanted.norm());
    Vec2 dv = wanted - vel_mps;
    if (dv.norm() > kMaxAccel * kTickS) dv = dv * (kMaxAccel * kTickS / dv.norm());
    vel_mps += dv;
    const double w = std::clamp(cmd_omega_radps, -kMaxOmega, kMaxOmega);
    omega_radps += std::clamp(w - omega_radps, -kMaxAlpha * kTickS, kMaxAlpha * kTickS);
    pos_m += vel_mps * kTickS;
    theta_rad += omega_radps * kTickS;
  }
  // A scripted motion at the given velocities (no servo).
  void move_tick(Vec2 vel, double omega) {
    vel_mps = vel;
    omega_radps = omega;
    pos_m += vel_mps * kTickS;
    theta_rad += omega_radps * kTickS;
  }
  // The centre of a ball on this robot's dribbler (front 75 mm + ball radius 21.5 mm).
  Vec2 dribbler_point() const {
    return pos_m + Vec2{std::cos(theta_rad), std::sin(theta_rad)} * (0.075 + 0.0215);
  }
};

// Vision's noise on detections, from one named stream.
class NoisyCamera {
 public:
  NoisyCamera(std::uint64_t seed, std::string_view name, double pos_std_m = 0.002,
              double theta_std_rad = 0.01)
      : stream_(seed, name), pos_std_m_(pos_std_m), theta_std_rad_(theta_std_rad) {}

  Vec2 noisy(Vec2 p) { return {stream_.normal(p.x, pos_std_m_), stream_.normal(p.y, pos_std_m_)}; }
  sim::wire::BallDetection ball(Vec2 p) { return {noisy(p), 1.0}; }
  sim::wire::RobotDetection own(int id, const TruthRobot& r) {
    sim::wire::RobotDetection d;
    d.id = id;
    d.pos_m = noisy(r.pos_m);
    d.theta_rad =
        std::remainder(stream_.normal(r.theta_rad, theta_std_rad_), 2.0 * std::numbers::pi);
    return d;
  }
  sim::wire::RobotDetection opponent(Vec2 p) {
    sim::wire::RobotDetection d;
    d.pos_m = noisy(p);
    return d;
  }
  sim::wire::RandomStream& stream() { return stream_; }

 private:
  sim::wire::RandomStream stream_;
  double pos_std_m_;
  double theta_std_rad_;
};

inline double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

}  // namespace stp::tracking::testing

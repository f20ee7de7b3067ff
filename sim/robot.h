// One omni-directional robot of the 2004 CMDragons kind (paper, sections 2.1 and 2.2.4): a
// 180 mm cylinder with a flat front that carries the kicker plate and the dribbler bar.
//
// The radio command is a velocity in the robot frame. The on-board servo of the paper (PID on
// wheel encoders) is modelled as an acceleration-limited velocity tracker at the physics rate:
// each tick the body gets the force that moves its velocity toward the command by at most
// max_accel * dt, so pushes from other bodies are resisted only by that bounded force.
// The kicker fires when a kick is commanded, it is charged and the ball is on the plate (a
// break-beam kicker). The dribbler, when on, pulls a ball that touches the front toward the bar
// and carries it with the robot, with a bounded force: turning or braking too hard, a hit or a
// push frees the ball. A watchdog stops a robot whose last command is too old.
//
// A robot fault (fault_config.h) changes it from the tick it is given on: a dead robot ignores
// its packets and its motors, kicker and dribbler stop; a spinning one ignores its packets and
// turns in place; a drifting one follows its packets with a constant velocity error.
#pragma once

#include <box2d/box2d.h>

#include <optional>

#include "sim/ball.h"
#include "sim/fault_config.h"
#include "sim/physics.h"
#include "sim/truth.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/time.h"

namespace sim {

struct RobotConfig {
  double radius_m = 0.09;           // 180 mm diameter (paper, Fig. 3)
  double height_m = 0.15;           // 150 mm tall (paper, Fig. 3)
  double front_distance_m = 0.075;  // centre to the flat front (kicker plate, dribbler bar)
  double mass_kg = 2.5;             // a 2004 omni robot with batteries (CMDragons: 2-3 kg)
  double max_speed_mps = 2.0;       // paper, section 2.1
  double max_accel_mps2 = 3.0;      // DESIGN.md section 7
  double max_omega_radps = 10.0;
  double max_alpha_radps2 = 40.0;      // angular acceleration of the servo
  double kick_speed_max_mps = 4.0;     // kicks are 3.5-4 m/s (paper, section 2.2.4)
  double kick_recharge_s = 0.5;        // capacitor recharge between kicks
  double kick_reach_m = 0.006;         // gap between ball and plate within which a kick connects
  double dribbler_max_force_n = 0.25;  // bounded hold: about 5.4 m/s^2 on the 46 g ball
  double dribbler_reach_m = 0.012;     // gap within which the spinning bar grips the ball
  double dribbler_hold_time_s = 0.05;  // time constant that pulls the ball onto the bar
  // The dribbler housing: a box ahead of the front, above the ball, as wide as the front. It
  // takes no part in collisions (the ball passes under it) but hides a held ball from above.
  double housing_length_m = 0.046;
  double housing_bottom_m = 0.045;
  double housing_top_m = 0.08;
  double watchdog_s = 0.1;  // stop when the last command is older than this
  double friction = 0.3;    // Coulomb friction of the robot's contacts
  bool operator==(const RobotConfig&) const = default;

  // Half the width of the flat front (the chord of the body circle).
  double front_half_width_m() const;
};

// What the kicker and dribbler did to the ball this tick.
struct BallHandling {
  bool kicked = false;
  bool dribbling = false;  // the dribbler is holding the ball
};

class Robot {
 public:
  Robot(Physics& physics, const RobotConfig& config, wire::TeamColour team, int id,
        wire::Vec2 pos_m, double theta_rad);

  wire::TeamColour team() const { return team_; }
  int id() const { return id_; }
  RobotTruth truth() const;
  const wire::RadioPacket& command() const { return command_; }
  bool watchdog_expired(wire::Time now) const;
  bool kicker_charged(wire::Time now) const { return now >= kicker_ready_; }
  int kicks() const { return kicks_; }
  const b2Body* body() const { return body_; }

  void place(wire::Vec2 pos_m, double theta_rad);
  // Moving as at a moment of a match: pose and velocities (world_state.h).
  void resume(const RobotTruth& truth);
  void receive(const wire::RadioPacket& packet, wire::Time now);
  // A fault from now on (the last one given holds).
  void fail(const RobotFault& fault) { fault_ = fault; }
  const std::optional<RobotFault>& fault() const { return fault_; }
  // The on-board servo: sets this tick's force and torque from the command (or the watchdog).
  void drive(wire::Time now, double dt_s);
  // Kicker, then dribbler, against the ball, before the physics step.
  BallHandling handle_ball(Ball& ball, wire::Time now, double dt_s);
  // The ball's centre in this robot's frame (x forward through the kicker).
  wire::Vec2 to_robot_frame(wire::Vec2 world_m) const;
  // True when the ball's edge is on the front within `reach_m` and within the front's width.
  bool ball_on_front(const Ball& ball, double reach_m) const;

 private:
  void build_body(Physics& physics, wire::Vec2 pos_m, double theta_rad);
  wire::Vec2 point_velocity(wire::Vec2 world_m) const;
  bool try_kick(Ball& ball, wire::Time now);
  bool dribble(Ball& ball, double dt_s);

  RobotConfig config_;
  wire::TeamColour team_;
  int id_;
  b2Body* body_ = nullptr;
  wire::RadioPacket command_;
  wire::Time command_time_{-1'000'000'000};
  wire::Time kicker_ready_{0};
  std::int64_t watchdog_ticks_ = 0;
  std::int64_t recharge_ticks_ = 0;
  int kicks_ = 0;
  std::optional<RobotFault> fault_;
  bool ignores_packets() const { return fault_ && fault_->kind != RobotFaultKind::kDrift; }
};

}  // namespace sim

// The golf ball: a Box2D bullet body with the two-phase rolling model (DESIGN.md section 7).
// After a kick or a collision the ball slides, decelerating at slide_decel_mps2, until its
// speed falls to roll_ratio (5/7) of the speed it had when sliding started; from then on it
// rolls, decelerating at roll_decel_mps2, until it stops. The 5/7 is the speed at which a
// solid sphere's sliding turns into rolling without slipping; the decelerations are those
// measured on SSL carpet by TIGERs Mannheim and ER-Force (their published ball models).
#pragma once

#include <box2d/box2d.h>

#include "sim/physics.h"
#include "sim/truth.h"

namespace sim {

struct BallConfig {
  double mass_kg = 0.046;  // SSL rules: a standard golf ball
  double radius_m = 0.0215;
  double slide_decel_mps2 = 3.6;  // two-phase model, sliding phase
  double roll_decel_mps2 = 0.35;  // two-phase model, rolling phase
  double roll_ratio = 5.0 / 7.0;  // slide -> roll at this fraction of the slide start speed
  double restitution = 0.6;       // against robots and walls (ER-Force measurements)
  double restitution_threshold_mps = 0.05;  // slower bounces are inelastic (Box2D default 1 m/s)
  // Coulomb friction of the ball's contacts. The 2-D body cannot spin, so any friction would
  // take a glancing ball's tangential speed at once; a real rolling ball keeps it through its
  // spin, which zero friction models best.
  double friction = 0.0;
  bool operator==(const BallConfig&) const = default;
};

enum class BallPhase { kStopped, kSliding, kRolling };

class Ball {
 public:
  Ball(Physics& physics, const BallConfig& config);

  BallTruth truth() const;
  BallPhase phase() const { return phase_; }
  // The speed at which the current sliding phase started.
  double slide_start_speed_mps() const { return slide_start_speed_; }
  const BallConfig& config() const { return config_; }
  b2Body& body() { return *body_; }

  // Puts the ball at rest or, with a velocity, sliding as if just kicked.
  void place(wire::Vec2 pos_m, wire::Vec2 vel_mps);
  // Puts the ball on the field in a given phase of its friction model, as it was at a moment of
  // a match (world_state.h).
  void resume(wire::Vec2 pos_m, wire::Vec2 vel_mps, BallPhase phase, double slide_start_speed_mps);
  // A kick or a contact changed the ball's velocity: sliding starts again from its speed.
  void restart_sliding();
  // Remembers the velocity before the physics step, to see afterwards whether a contact changed it.
  void before_step();
  // After the physics step: restarts sliding if a contact changed the velocity, then applies one
  // tick of friction. `held` means the dribbler controls the ball and carpet friction waits.
  void after_step(double dt_s, bool held);

 private:
  void set_velocity(wire::Vec2 vel_mps);
  wire::Vec2 velocity() const;

  BallConfig config_;
  b2Body* body_ = nullptr;
  BallPhase phase_ = BallPhase::kStopped;
  double slide_start_speed_ = 0.0;
  wire::Vec2 velocity_before_step_;
  bool was_held_ = false;
};

}  // namespace sim

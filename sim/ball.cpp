// The ball body and its two-phase friction; see ball.h.
#include "sim/ball.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {

namespace {
// Below this change of velocity (m/s) over a step, no contact touched the ball: Box2D leaves a
// free body's velocity unchanged, so any larger change is a collision.
constexpr double kContactDeltaMps = 1e-4;
}  // namespace

Ball::Ball(Physics& physics, const BallConfig& config) : config_(config) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.bullet = true;         // continuous collision: a 4 m/s ball must not tunnel through a robot
  def.fixedRotation = true;  // spin is part of the two-phase model, not of the 2-D body
  def.linearDamping = 0.0f;
  body_ = physics.world().CreateBody(&def);

  b2CircleShape circle;
  circle.m_radius = to_b2_length(config.radius_m);
  const double area_units = std::numbers::pi * circle.m_radius * circle.m_radius;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(config.mass_kg / area_units);
  fixture.friction = static_cast<float>(config.friction);
  fixture.restitution = static_cast<float>(config.restitution);
  fixture.restitutionThreshold = to_b2_length(config.restitution_threshold_mps);
  fixture.userData.pointer = static_cast<std::uintptr_t>(BodyKind::kBall);
  body_->CreateFixture(&fixture);
}

BallTruth Ball::truth() const {
  return {from_b2(body_->GetPosition()), velocity()};
}

wire::Vec2 Ball::velocity() const {
  return from_b2(body_->GetLinearVelocity());
}

void Ball::set_velocity(wire::Vec2 vel_mps) {
  body_->SetLinearVelocity(to_b2(vel_mps));
}

void Ball::place(wire::Vec2 pos_m, wire::Vec2 vel_mps) {
  body_->SetTransform(to_b2(pos_m), 0.0f);
  set_velocity(vel_mps);
  restart_sliding();
}

void Ball::resume(wire::Vec2 pos_m, wire::Vec2 vel_mps, BallPhase phase,
                  double slide_start_speed_mps) {
  body_->SetTransform(to_b2(pos_m), 0.0f);
  set_velocity(vel_mps);
  phase_ = phase;
  slide_start_speed_ = slide_start_speed_mps;
  was_held_ = false;
}

void Ball::restart_sliding() {
  slide_start_speed_ = velocity().norm();
  phase_ = slide_start_speed_ > 0.0 ? BallPhase::kSliding : BallPhase::kStopped;
}

void Ball::before_step() {
  velocity_before_step_ = velocity();
}

void Ball::after_step(double dt_s, bool held) {
  const wire::Vec2 v = velocity();
  if (held) {
    was_held_ = true;
    return;
  }
  if (was_held_ || (v - velocity_before_step_).norm() > kContactDeltaMps) {
    was_held_ = false;
    restart_sliding();
  }
  const double speed = v.norm();
  if (phase_ == BallPhase::kStopped || speed == 0.0) {
    phase_ = BallPhase::kStopped;
    set_velocity({});
    return;
  }
  const double decel =
      phase_ == BallPhase::kSliding ? config_.slide_decel_mps2 : config_.roll_decel_mps2;
  double new_speed = speed - decel * dt_s;
  const double roll_speed = config_.roll_ratio * slide_start_speed_;
  if (phase_ == BallPhase::kSliding && new_speed <= roll_speed) {
    // The switch falls inside this tick: the rest of the tick is spent rolling.
    const double rolling_s = dt_s - std::max(0.0, speed - roll_speed) / decel;
    new_speed = std::min(speed, roll_speed) - config_.roll_decel_mps2 * rolling_s;
    phase_ = BallPhase::kRolling;
  }
  if (new_speed <= 0.0) {
    phase_ = BallPhase::kStopped;
    new_speed = 0.0;
  }
  set_velocity(v * (new_speed / speed));
}

}  // namespace sim

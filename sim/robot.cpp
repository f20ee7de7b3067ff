// Robot body, servo, kicker and dribbler; see robot.h.
#include "sim/robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sim {

namespace {

constexpr int kArcSegments = 13;  // polygon sides approximating the round back (1.6 mm sag)

wire::Vec2 clamp_norm(wire::Vec2 v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? v * (max_norm / n) : v;
}

double clamp_abs(double v, double max_abs) {
  return std::clamp(v, -max_abs, max_abs);
}

}  // namespace

double RobotConfig::front_half_width_m() const {
  return std::sqrt(std::max(0.0, radius_m * radius_m - front_distance_m * front_distance_m));
}

Robot::Robot(Physics& physics, const RobotConfig& config, wire::TeamColour team, int id,
             wire::Vec2 pos_m, double theta_rad)
    : config_(config),
      team_(team),
      id_(id),
      watchdog_ticks_(physics.rate().ticks(config.watchdog_s)),
      recharge_ticks_(physics.rate().ticks(config.kick_recharge_s)) {
  build_body(physics, pos_m, theta_rad);
}

// The outline is convex (a circle cut by the front chord); Box2D polygons have at most 8
// vertices, so the outline is split into fans that share the first vertex.
void Robot::build_body(Physics& physics, wire::Vec2 pos_m, double theta_rad) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(pos_m);
  def.angle = static_cast<float>(theta_rad);
  def.linearDamping = 0.0f;
  def.angularDamping = 0.0f;
  body_ = physics.world().CreateBody(&def);

  // Vertices sit inside the true radius by Box2D's polygon skin, so the skin ends on it.
  const double r = config_.radius_m - b2_polygonRadius / kUnitsPerMetre;
  const double f = config_.front_distance_m - b2_polygonRadius / kUnitsPerMetre;
  const double half_angle = std::acos(std::clamp(f / r, -1.0, 1.0));
  std::vector<b2Vec2> outline;
  for (int i = 0; i <= kArcSegments; ++i) {
    const double a = half_angle + (2 * std::numbers::pi - 2 * half_angle) * i / kArcSegments;
    outline.push_back(to_b2({r * std::cos(a), r * std::sin(a)}));
  }
  const int n = static_cast<int>(outline.size());
  for (int start = 1; start < n - 1; start += b2_maxPolygonVertices - 2) {
    std::vector<b2Vec2> piece{outline[0]};
    for (int i = start; i < std::min(n, start + b2_maxPolygonVertices - 1); ++i) {
      piece.push_back(outline[i]);
    }
    b2PolygonShape shape;
    shape.Set(piece.data(), static_cast<int>(piece.size()));
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.density = 1.0f;
    fixture.friction = static_cast<float>(config_.friction);
    fixture.restitution = 0.0f;  // the ball's restitution sets ball-robot bounces (max rule)
    fixture.restitutionThreshold = to_b2_length(1.0);
    fixture.userData.pointer = static_cast<std::uintptr_t>(BodyKind::kRobot);
    body_->CreateFixture(&fixture);
  }
  const float scale = static_cast<float>(config_.mass_kg / body_->GetMass());
  for (b2Fixture* fx = body_->GetFixtureList(); fx != nullptr; fx = fx->GetNext()) {
    fx->SetDensity(scale);
  }
  body_->ResetMassData();
}

RobotTruth Robot::truth() const {
  return {team_,
          id_,
          from_b2(body_->GetPosition()),
          static_cast<double>(body_->GetAngle()),
          from_b2(body_->GetLinearVelocity()),
          static_cast<double>(body_->GetAngularVelocity())};
}

bool Robot::watchdog_expired(wire::Time now) const {
  return now - command_time_ > watchdog_ticks_;
}

void Robot::place(wire::Vec2 pos_m, double theta_rad) {
  body_->SetTransform(to_b2(pos_m), static_cast<float>(theta_rad));
  body_->SetLinearVelocity({0.0f, 0.0f});
  body_->SetAngularVelocity(0.0f);
}

void Robot::resume(const RobotTruth& t) {
  body_->SetTransform(to_b2(t.pos_m), static_cast<float>(t.theta_rad));
  body_->SetLinearVelocity(to_b2(t.vel_mps));
  body_->SetAngularVelocity(static_cast<float>(t.omega_radps));
}

void Robot::receive(const wire::RadioPacket& packet, wire::Time now) {
  if (ignores_packets()) return;
  command_ = packet;
  command_time_ = now;
}

void Robot::drive(wire::Time now, double dt_s) {
  const bool stale = watchdog_expired(now) || ignores_packets();
  const double theta = body_->GetAngle();
  wire::Vec2 wanted_robot = stale ? wire::Vec2{} : wire::Vec2{command_.vx_mps, command_.vy_mps};
  double wanted_omega = stale ? 0.0 : clamp_abs(command_.omega_radps, config_.max_omega_radps);
  if (fault_ && fault_->kind == RobotFaultKind::kSpin) wanted_omega = fault_->spin_radps;
  if (fault_ && fault_->kind == RobotFaultKind::kDrift && !stale) wanted_robot += fault_->drift_mps;
  const wire::Vec2 wanted = clamp_norm(wanted_robot.rotated(theta), config_.max_speed_mps);

  const wire::Vec2 v = from_b2(body_->GetLinearVelocity());
  const wire::Vec2 accel = clamp_norm((wanted - v) / dt_s, config_.max_accel_mps2);
  const double alpha =
      clamp_abs((wanted_omega - body_->GetAngularVelocity()) / dt_s, config_.max_alpha_radps2);
  body_->ApplyForceToCenter(to_b2(accel * body_->GetMass()), true);
  body_->ApplyTorque(static_cast<float>(body_->GetInertia() * alpha), true);
}

wire::Vec2 Robot::to_robot_frame(wire::Vec2 world_m) const {
  return (world_m - from_b2(body_->GetPosition())).rotated(-body_->GetAngle());
}

bool Robot::ball_on_front(const Ball& ball, double reach_m) const {
  const wire::Vec2 b = to_robot_frame(ball.truth().pos_m);
  const double gap = b.x - ball.config().radius_m - config_.front_distance_m;
  return gap >= -0.5 * ball.config().radius_m && gap <= reach_m &&
         std::abs(b.y) <= config_.front_half_width_m();
}

wire::Vec2 Robot::point_velocity(wire::Vec2 world_m) const {
  return from_b2(body_->GetLinearVelocityFromWorldPoint(to_b2(world_m)));
}

BallHandling Robot::handle_ball(Ball& ball, wire::Time now, double dt_s) {
  if (watchdog_expired(now) || ignores_packets()) return {};
  BallHandling h;
  h.kicked = command_.kick_speed_mps > 0.0 && try_kick(ball, now);
  h.dribbling = !h.kicked && command_.dribble && dribble(ball, dt_s);
  return h;
}

bool Robot::try_kick(Ball& ball, wire::Time now) {
  if (!kicker_charged(now) || !ball_on_front(ball, config_.kick_reach_m)) return false;
  const double speed = std::min(command_.kick_speed_mps, config_.kick_speed_max_mps);
  const wire::Vec2 heading = wire::Vec2{1.0, 0.0}.rotated(body_->GetAngle());
  const wire::Vec2 ball_pos = from_b2(ball.body().GetPosition());
  ball.body().SetLinearVelocity(to_b2(point_velocity(ball_pos) + heading * speed));
  ball.restart_sliding();
  kicker_ready_ = now + recharge_ticks_;
  ++kicks_;
  return true;
}

// Pulls the ball toward its resting place on the bar and matches its velocity to the bar's,
// within the dribbler's force bound; the reaction acts on the robot.
bool Robot::dribble(Ball& ball, double dt_s) {
  if (!ball_on_front(ball, config_.dribbler_reach_m)) return false;
  const BallConfig& bc = ball.config();
  const wire::Vec2 ball_pos = from_b2(ball.body().GetPosition());
  const wire::Vec2 local = to_robot_frame(ball_pos);
  const wire::Vec2 rest_local{config_.front_distance_m + bc.radius_m, local.y};
  const wire::Vec2 rest = from_b2(body_->GetWorldPoint(to_b2(rest_local)));
  const wire::Vec2 target_vel =
      point_velocity(rest) + (rest - ball_pos) / config_.dribbler_hold_time_s;
  const wire::Vec2 ball_vel = from_b2(ball.body().GetLinearVelocity());
  const wire::Vec2 accel =
      clamp_norm((target_vel - ball_vel) / dt_s, config_.dribbler_max_force_n / bc.mass_kg);
  const b2Vec2 force = to_b2(accel * bc.mass_kg);
  ball.body().ApplyForceToCenter(force, true);
  body_->ApplyForce(-force, ball.body().GetPosition(), true);
  return true;
}

}  // namespace sim

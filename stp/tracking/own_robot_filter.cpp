// The own-robot filter with the servo model; see own_robot_filter.h.
#include "stp/tracking/own_robot_filter.h"

#include <algorithm>
#include <cmath>

#include "sim/wire/angle.h"

namespace stp::tracking {

namespace {

using sim::wire::Time;
using sim::wire::Vec2;

// Squared velocity difference (m^2/s^2) below which the servo has reached its command.
constexpr double kSettledSpeed2 = 1e-24;

// The world-frame velocity the servo aims at: the command turned by the heading, limited to
// the robot's top speed (as the robot's firmware does).
Vec2 wanted_velocity(const TimedCommand* command, double theta_rad, double max_speed_mps) {
  if (command == nullptr) return {};
  const Vec2 v = command->vel_mps.rotated(theta_rad);
  const double n = v.norm();
  return n > max_speed_mps ? v * (max_speed_mps / n) : v;
}

// True when a straight move from `a` by `d` stays a robot radius clear of every wall (the
// field box is convex, so both ends clear means the whole move is).
bool clear_of_walls(Vec2 a, Vec2 d, const RobotWalls& w) {
  const Vec2 b = a + d;
  const double x = w.end_x_m - w.radius_m, y = w.side_y_m - w.radius_m;
  return std::abs(a.x) <= x && std::abs(a.y) <= y && std::abs(b.x) <= x && std::abs(b.y) <= y;
}

// Past a wall line by more than this, a state is not a robot on this field (a bad estimate,
// or a robot lifted off): it moves without walls.
constexpr double kOutsideMarginM = 0.05;

bool on_field(const Vec<6>& x, const RobotWalls& w) {
  return std::abs(x(0)) <= w.goal_back_x_m + kOutsideMarginM &&
         std::abs(x(1)) <= w.side_y_m + kOutsideMarginM;
}

}  // namespace

OwnRobotFilter::OwnRobotFilter(const OwnRobotFilterConfig& config, sim::wire::TickRate rate,
                               const sim::wire::FieldGeometry& field, const BodyGeometry& body)
    : config_(config),
      rate_(rate),
      latency_ticks_(rate.ticks(config.radio_latency_s)),
      timeout_ticks_(rate.ticks(config.command_timeout_s)),
      walls_(robot_walls(field, body.robot_radius_m, body.front_distance_m, config.wall_friction)) {
}

bool OwnRobotFilter::record_command(const sim::wire::RadioPacket& packet, Time sent) {
  return history_.record(
      {sent + latency_ticks_, {packet.vx_mps, packet.vy_mps}, packet.omega_radps});
}

void OwnRobotFilter::initialise(Time t, const PoseMeasurement& z) {
  state_.x << z.pos_m.x, z.pos_m.y, sim::wire::wrap_angle(z.theta_rad), 0.0, 0.0, 0.0;
  const double p = config_.position_std_m * config_.position_std_m;
  const double v = config_.initial_velocity_std_mps * config_.initial_velocity_std_mps;
  const double w = config_.initial_omega_std_radps * config_.initial_omega_std_radps;
  state_.P = Vec<6>(p, p, config_.theta_std_rad * config_.theta_std_rad, v, v, w).asDiagonal();
  state_.time = t;
  valid_ = true;
  seen_ = true;
  last_seen_ = t;
  outliers_ = 0;
  past_count_ = 0;
  linear_ = {};
  angular_ = {};
  remember(t);
}

void OwnRobotFilter::remember(Time t) {
  past_[past_next_] = {state_.x, t};
  past_next_ = (past_next_ + 1) % kPastMeans;
  past_count_ = std::min(past_count_ + 1, kPastMeans);
}

// Predicts the newest kept posterior at least model_check_horizon_s older than `t` to `t` by
// both models, smooths their squared errors against `z` and picks the model (see the header).
void OwnRobotFilter::judge_models(Time t, const PoseMeasurement& z) {
  const std::int64_t horizon = rate_.ticks(config_.model_check_horizon_s);
  // The newest posterior at least a horizon old, and one a horizon older still.
  const PastMean* from = nullptr;
  const PastMean* before = nullptr;
  for (std::size_t k = 1; k <= past_count_; ++k) {
    const PastMean& m = past_[(past_next_ + kPastMeans - k) % kPastMeans];
    if (from == nullptr && t - m.time >= horizon) {
      from = &m;
    } else if (from != nullptr && from->time - m.time >= horizon) {
      before = &m;
      break;
    }
  }
  if (from == nullptr || before == nullptr) return;
  // With no command in force over the check the commanded model is the free one (constant
  // velocity): there is nothing to judge, and a switch would only throw away the velocity.
  if (!history_.active_at(from->time) && history_.next_change_after(from->time).value_or(t) >= t) {
    linear_ = {};
    angular_ = {};
    return;
  }
  // The free model moves on with the motion the measurements showed, not with the velocity
  // the commands put into the posterior: that is the model on trial.
  Vec<6> commanded = from->x, free = from->x;
  const double span_s = rate_.seconds(from->time - before->time);
  free.segment<2>(3) = (from->x.head<2>() - before->x.head<2>()) / span_s;
  free(5) = sim::wire::wrap_angle(from->x(2) - before->x(2)) / span_s;
  advance_mean(commanded, from->time, t, {});
  coast(free, from->time, t);
  // Translation and rotation are judged apart: a robot held in place still turns as told, and
  // one spun by a contact may still drive as told.
  const auto position_error2 = [&](const Vec<6>& x) {
    return (Vec2{x(0), x(1)} - z.pos_m).squared_norm();
  };
  const auto heading_error2 = [&](const Vec<6>& x) {
    const double e = sim::wire::wrap_angle(z.theta_rad - x(2));
    return e * e;
  };
  static constexpr std::array<int, 2> kVelocity{3, 4};
  static constexpr std::array<int, 1> kTurnRate{5};
  const double v = config_.initial_velocity_std_mps, o = config_.initial_omega_std_radps;
  judge(linear_, position_error2(commanded), position_error2(free), config_.model_error_floor_m,
        kVelocity, v * v);
  judge(angular_, heading_error2(commanded), heading_error2(free),
        config_.model_turn_error_floor_rad, kTurnRate, o * o);
}

// Smooths one channel's squared errors (in the unit of `floor`) and switches its model (see the
// header). On the switch to the free model the rates the commands gave are wrong: their variance
// grows by `rate_var` (at the state indices `rates`) so that the next measurements find them.
void OwnRobotFilter::judge(Channel& c, double commanded_error2, double free_error2, double floor,
                           std::span<const int> rates, double rate_var) {
  const double w = config_.model_error_weight;
  c.commanded_error2 = (1.0 - w) * c.commanded_error2 + w * commanded_error2;
  c.free_error2 = (1.0 - w) * c.free_error2 + w * free_error2;
  const double floor2 = floor * floor;
  const double ratio2 = config_.disturbed_ratio * config_.disturbed_ratio;
  if (!c.disturbed && c.commanded_error2 > floor2 && c.commanded_error2 > ratio2 * c.free_error2) {
    c.disturbed = true;
    for (const int i : rates) state_.P(i, i) += rate_var;
  } else if (c.disturbed && (c.commanded_error2 < floor2 || c.commanded_error2 < c.free_error2)) {
    c.disturbed = false;
  }
}

void OwnRobotFilter::update(Time t, const std::optional<PoseMeasurement>& z,
                            TrackingDiagnostics& diagnostics) {
  if (!valid_) {
    if (z) initialise(t, *z);
    return;
  }
  if (z) judge_models(t, *z);
  state_ = propagate(state_, t);
  seen_ = false;
  if (!z) {
    // Unseen for too long: the robot has left the field (or vision lost it); forget it.
    if (rate_.seconds(t - last_seen_) > config_.lost_s) valid_ = false;
    return;
  }
  const Vec<3> y(z->pos_m.x - state_.x(0), z->pos_m.y - state_.x(1),
                 sim::wire::wrap_angle(z->theta_rad - state_.x(2)));
  const Vec<3> r(config_.position_std_m, config_.position_std_m, config_.theta_std_rad);
  const Innovation<3> inn = innovation<6, 3>(state_.P, y, Mat<3>(r.cwiseAbs2().asDiagonal()));
  const bool push = y.head<2>().norm() <= config_.push_max_m;
  if (inn.mahalanobis2 > config_.gate_chi2 && !(disturbed() && push)) {
    // A wrong identification is ignored once; a robot that was moved by hand resets.
    ++diagnostics.robot_outliers;
    if (++outliers_ >= config_.outliers_to_reset) {
      ++diagnostics.robot_resets;
      initialise(t, *z);
    }
    return;
  }
  correct<6, 3>(state_.x, state_.P, inn);
  state_.x(2) = sim::wire::wrap_angle(state_.x(2));
  seen_ = true;
  last_seen_ = t;
  outliers_ = 0;
  remember(t);
}

OwnRobotFilter::State OwnRobotFilter::propagate(State s, Time to) const {
  if (to <= s.time) return s;
  const double dt = rate_.seconds(to - s.time);
  const bool known = history_.active_at(s.time).has_value();
  const FreeChannels free{linear_.disturbed, angular_.disturbed};
  if (free.linear && free.angular) {
    coast(s.x, s.time, to);
  } else {
    advance_mean(s.x, s.time, to, free);
  }
  propagate_constant_velocity<6>(s.P, dt);
  const double q_lin =
      known && !free.linear ? config_.commanded_accel_noise_m2ps3 : config_.free_accel_noise_m2ps3;
  // A pushed robot's turn still follows its command, but the contact torques it too: its turn
  // is as uncertain as a free one's.
  const double q_ang = known && !free.angular && !free.linear
                           ? config_.commanded_alpha_noise_rad2ps3
                           : config_.free_alpha_noise_rad2ps3;
  add_white_accel_noise<6>(s.P, 0, 3, q_lin, dt);
  add_white_accel_noise<6>(s.P, 1, 4, q_lin, dt);
  add_white_accel_noise<6>(s.P, 2, 5, q_ang, dt);
  s.x(2) = sim::wire::wrap_angle(s.x(2));
  s.time = to;
  return s;
}

// The free model: constant velocity and turn rate, stopped by the walls.
void OwnRobotFilter::coast(Vec<6>& x, Time from, Time to) const {
  const std::int64_t ticks = to - from;
  if (ticks <= 0) return;
  const double dt = rate_.dt_s();
  const Vec2 step = Vec2{x(3), x(4)} * (dt * static_cast<double>(ticks));
  if (!on_field(x, walls_) || clear_of_walls({x(0), x(1)}, step, walls_)) {
    x.head<3>() += (dt * static_cast<double>(ticks)) * x.tail<3>();
    return;
  }
  for (std::int64_t k = 0; k < ticks; ++k) {
    Vec2 p{x(0), x(1)}, v{x(3), x(4)};
    x(2) += dt * x(5);
    constrain_by_walls(p, v, x(2), walls_, dt);
    x(0) = p.x;
    x(1) = p.y;
    x(3) = v.x;
    x(4) = v.y;
  }
}

// Splits [from, to) where the command in force changes (a newer command starts, or the last
// one times out and the watchdog stops the robot) and runs each piece.
void OwnRobotFilter::advance_mean(Vec<6>& x, Time from, Time to, FreeChannels free) const {
  Time t = from;
  while (t < to) {
    const std::optional<TimedCommand> command = history_.active_at(t);
    Time end = std::min(to, history_.next_change_after(t).value_or(to));
    if (!command) {
      // No command known: constant velocity.
      coast(x, t, end);
      t = end;
      continue;
    }
    const Time expiry = command->acts_at + (timeout_ticks_ + 1);
    if (t < expiry) {
      end = std::min(end, expiry);
      servo_ticks(x, &*command, end - t, free);
    } else {
      servo_ticks(x, nullptr, end - t, free);
    }
    t = end;
  }
}

// The robot's servo, one physics tick at a time, in the order of the simulator's tick: the
// velocity moves toward the wanted one by at most max_accel * dt, the walls take what they
// block, then the pose integrates the new velocity (semi-implicit Euler, as Box2D). `command`
// null: the watchdog stopped the robot. A channel in `free` is not servoed: it keeps its rate
// (the free model), the walls still taking what they block.
void OwnRobotFilter::servo_ticks(Vec<6>& x, const TimedCommand* command, std::int64_t ticks,
                                 FreeChannels free) const {
  const double dt = rate_.dt_s();
  const double max_dv = config_.max_accel_mps2 * dt;
  const double max_dw = config_.max_alpha_radps2 * dt;
  const double commanded_w =
      command ? std::clamp(command->omega_radps, -config_.max_omega_radps, config_.max_omega_radps)
              : 0.0;
  const bool walls = on_field(x, walls_);
  for (std::int64_t k = 0; k < ticks; ++k) {
    const double wanted_w = free.angular ? x(5) : commanded_w;
    const Vec2 wanted =
        free.linear ? Vec2{x(3), x(4)} : wanted_velocity(command, x(2), config_.max_speed_mps);
    Vec2 dv = wanted - Vec2{x(3), x(4)};
    // Settled on a command without turning, clear of the walls: the rest is a straight line.
    if (dv.squared_norm() < kSettledSpeed2 && x(5) == 0.0 && wanted_w == 0.0) {
      const Vec2 step = Vec2{x(3), x(4)} * (static_cast<double>(ticks - k) * dt);
      if (!walls || clear_of_walls({x(0), x(1)}, step, walls_)) {
        x.head<2>() += static_cast<double>(ticks - k) * dt * x.segment<2>(3);
        return;
      }
    }
    const double n = dv.norm();
    if (n > max_dv) dv = dv * (max_dv / n);
    x(5) += std::clamp(wanted_w - x(5), -max_dw, max_dw);
    x(2) += dt * x(5);
    Vec2 p{x(0), x(1)}, v = Vec2{x(3), x(4)} + dv;
    if (walls) {
      constrain_by_walls(p, v, x(2), walls_, dt);
    } else {
      p = p + v * dt;
    }
    x(0) = p.x;
    x(1) = p.y;
    x(3) = v.x;
    x(4) = v.y;
  }
}

OwnRobotBelief OwnRobotFilter::belief(int id, Time now) const {
  const State s = propagate(state_, now);
  OwnRobotBelief b;
  b.id = id;
  b.pos_m = {s.x(0), s.x(1)};
  b.theta_rad = s.x(2);
  b.vel_mps = {s.x(3), s.x(4)};
  b.omega_radps = s.x(5);
  b.pos_std_m = std::sqrt(0.5 * (s.P(0, 0) + s.P(1, 1)));
  b.theta_std_rad = std::sqrt(s.P(2, 2));
  b.seen = seen_;
  b.age_s = rate_.seconds(std::max<std::int64_t>(0, now - last_seen_));
  return b;
}

}  // namespace stp::tracking

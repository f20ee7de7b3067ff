// The ball filter: two-phase prediction, gating, kicks, and the ball on a dribbler; see
// ball_filter.h.
#include "stp/tracking/ball_filter.h"

#include <algorithm>
#include <cmath>

namespace stp::tracking {

namespace {

using sim::wire::Time;
using sim::wire::Vec2;

Vec2 pos_of(const Vec<4>& x) {
  return {x(0), x(1)};
}
Vec2 vel_of(const Vec<4>& x) {
  return {x(2), x(3)};
}

}  // namespace

BallFilter::BallFilter(const BallFilterConfig& config, const BodyGeometry& body,
                       sim::wire::TickRate rate)
    : config_(config), body_(body), rate_(rate) {
  const double r = config.measurement_std_m * config.measurement_std_m;
  R_ = Vec<2>(r, r).asDiagonal();
}

// ---- Prediction -------------------------------------------------------------------------

BallFilter::State BallFilter::propagate(State s, Time to, const RobotsView& robots) const {
  if (to <= s.time) return s;
  if (holder_) {
    if (const std::optional<ViewedRobot> robot = robots.find(holder_->who)) {
      hold(s, *robot);
      s.time = to;
      return s;
    }
  }
  const double dt = rate_.seconds(to - s.time);
  const BallStep step = advance_ball(s.x, s.phase, dt, config_);
  const bool near = near_robot(pos_of(s.x), robots) || near_robot(pos_of(step.x), robots);
  const double q = near                                   ? config_.near_robot_noise_m2ps3
                   : s.phase.phase == BallPhase::kSliding ? config_.sliding_noise_m2ps3
                                                          : config_.rolling_noise_m2ps3;
  s.P = (step.F * s.P * step.F.transpose()).eval();
  add_white_accel_noise<4>(s.P, 0, 2, q, dt);
  add_white_accel_noise<4>(s.P, 1, 3, q, dt);
  if (s.phase.phase == BallPhase::kSliding && step.phase.phase == BallPhase::kRolling) {
    // The switch to rolling came at an estimated moment: its error is a speed error along the
    // direction of motion, which the rolling frames must be free to correct.
    const double speed = step.x.tail<2>().norm();
    if (speed > 0.0) {
      const Eigen::Vector2d dir = step.x.tail<2>() / speed;
      const double sd = config_.switch_speed_std_mps;
      s.P.bottomRightCorner<2, 2>() += sd * sd * dir * dir.transpose();
    }
  }
  s.x = step.x;
  s.phase = step.phase;
  s.time = to;
  return s;
}

bool BallFilter::near_robot(Vec2 pos_m, const RobotsView& robots) const {
  const double d2 = config_.near_robot_distance_m * config_.near_robot_distance_m;
  for (const ViewedRobot& r : robots.robots()) {
    if ((pos_m - r.pos_m).squared_norm() < d2) return true;
  }
  return false;
}

Vec2 BallFilter::dribbler_point(const ViewedRobot& robot, Vec2 bearing) const {
  const Vec2 ahead =
      robot.theta_rad ? Vec2{std::cos(*robot.theta_rad), std::sin(*robot.theta_rad)} : bearing;
  return robot.pos_m + ahead * body_.dribbler_offset_m();
}

// On the dribbler the ball moves with the robot's front: the robot's velocity plus its turn.
void BallFilter::hold(State& s, const ViewedRobot& robot) const {
  const Vec2 point = dribbler_point(robot, holder_ ? holder_->bearing : Vec2{1.0, 0.0});
  const Vec2 arm = point - robot.pos_m;
  const Vec2 vel =
      robot.theta_rad ? robot.vel_mps + Vec2{-arm.y, arm.x} * robot.omega_radps : robot.vel_mps;
  s.x << point.x, point.y, vel.x, vel.y;
  const double p = config_.dribbler_position_std_m * config_.dribbler_position_std_m;
  const double v = config_.dribbler_velocity_std_mps * config_.dribbler_velocity_std_mps;
  s.P = Vec<4>(p, p, v, v).asDiagonal();
  s.phase = {BallPhase::kRolling, 0.0};
}

// ---- One frame --------------------------------------------------------------------------

void BallFilter::update(Time t, std::span<const Vec2> candidates, const RobotsView& robots,
                        TrackingDiagnostics& diagnostics) {
  if (!valid_) {
    if (!candidates.empty()) acquire(t, candidates.front());
    return;
  }
  if (holder_ && !robots.find(holder_->who)) holder_.reset();  // its robot is no longer tracked
  previous_frame_ = state_.time;
  state_ = propagate(state_, t, robots);

  std::optional<Innovation<2>> best;
  Vec2 best_z;
  for (const Vec2& z : candidates) {
    const Innovation<2> inn = innovation_of(z);
    if (inn.mahalanobis2 <= config_.gate_chi2 && (!best || inn.mahalanobis2 < best->mahalanobis2)) {
      best = inn;
      best_z = z;
    }
  }
  if (best) {
    accept(t, best_z, *best, robots);
  } else if (!candidates.empty()) {
    reject(t, candidates.front(), robots, diagnostics);
  } else {
    seen_ = false;
    if (!holder_) try_hold(t, robots);
  }
}

Innovation<2> BallFilter::innovation_of(Vec2 z) const {
  return innovation<4, 2>(state_.P, Vec<2>(z.x - state_.x(0), z.y - state_.x(1)), R_);
}

void BallFilter::acquire(Time t, Vec2 z) {
  const double v = config_.initial_velocity_std_mps * config_.initial_velocity_std_mps;
  state_.x << z.x, z.y, 0.0, 0.0;
  state_.P = Vec<4>(R_(0, 0), R_(1, 1), v, v).asDiagonal();
  state_.phase = {BallPhase::kRolling, 0.0};
  state_.time = t;
  valid_ = true;
  holder_.reset();
  mark_seen(t, z);
}

void BallFilter::mark_seen(Time t, Vec2 z) {
  seen_ = true;
  last_seen_ = t;
  last_seen_x_ = state_.x;
  last_sighting_ = Sighting{z, t};
  if (vel_of(state_.x).norm() < config_.kick_from_rest_speed_mps) rest_sighting_ = last_sighting_;
  pending_.reset();
}

void BallFilter::accept(Time t, Vec2 z, const Innovation<2>& inn, const RobotsView& robots) {
  const Vec2 vel_before = vel_of(state_.x);
  const std::optional<Sighting> previous = last_sighting_;
  const std::optional<Sighting> origin = recent_rest(t);
  correct<4, 2>(state_.x, state_.P, inn);
  mark_seen(t, z);
  if (holder_) {
    // Seen again: the dribbler let the ball go, and off the bar it slides (as in the sim).
    holder_.reset();
    restart_sliding(rate_.seconds(t), std::nullopt);
    return;
  }
  const bool contact = near_robot(pos_of(state_.x), robots) &&
                       (vel_of(state_.x) - vel_before).norm() > config_.contact_speed_change_mps;
  if (contact) {
    restart_sliding(
        previous ? 0.5 * (rate_.seconds(previous->time) + rate_.seconds(t)) : rate_.seconds(t),
        origin);
  }
  refine_slide();
}

void BallFilter::reject(Time t, Vec2 z, const RobotsView& robots,
                        TrackingDiagnostics& diagnostics) {
  ++diagnostics.ball_outliers;
  const bool lost = rate_.seconds(t - last_seen_) > config_.lost_s;
  if (holder_) {
    // Seen away from the dribbler that held it: kicked or dropped from the bar, where it was
    // at the previous frame.
    const Sighting on_bar{pos_of(state_.x), previous_frame_};
    if (vel_of(state_.x).norm() < config_.kick_from_rest_speed_mps) rest_sighting_ = on_bar;
    ++diagnostics.ball_resets;
    reset(t, z, on_bar);
    return;
  }
  const bool kick_zone =
      near_robot(pos_of(state_.x), robots) || near_robot(pos_of(last_seen_x_), robots);
  if (kick_zone || lost) {
    ++diagnostics.ball_resets;
    reset(t, z, lost ? std::nullopt : last_sighting_);
    return;
  }
  if (pending_) {
    const double dt = rate_.seconds(t - pending_->time);
    const bool agrees =
        dt > 0.0 && dt <= config_.reset_velocity_window_s &&
        (z - pending_->pos_m).norm() <= config_.max_speed_mps * dt + config_.reset_margin_m;
    if (agrees) {
      ++diagnostics.ball_resets;
      reset(t, z, pending_);
      return;
    }
  }
  pending_ = Sighting{z, t};
  seen_ = false;
}

// Starts again at the measurement. With a recent earlier sighting the velocity is the
// difference of the two (low if a kick fell between them; the next frames correct it, the
// velocity's uncertainty being large) and the ball slides from a kick or contact half-way
// between them. Without a recent sighting the ball starts at rest, rolling, as a newly seen one.
void BallFilter::reset(Time t, Vec2 z, const std::optional<Sighting>& previous) {
  const double gap_s = previous ? rate_.seconds(t - previous->time) : 0.0;
  const bool has_velocity = previous && gap_s > 0.0 && gap_s <= config_.reset_velocity_window_s;
  const Vec2 v = has_velocity ? (z - previous->pos_m) / gap_s : Vec2{};
  const double sd =
      has_velocity ? config_.reset_velocity_std_mps : config_.initial_velocity_std_mps;
  const std::optional<Sighting> origin = recent_rest(t);
  state_.x << z.x, z.y, v.x, v.y;
  state_.P = Vec<4>(R_(0, 0), R_(1, 1), sd * sd, sd * sd).asDiagonal();
  state_.phase = {BallPhase::kRolling, 0.0};
  state_.time = t;
  holder_.reset();
  mark_seen(t, z);
  if (has_velocity) restart_sliding(rate_.seconds(t) - 0.5 * gap_s, origin);
}

// The last sighting of the ball at rest (or slow), if recent: a kick from a dribbler or from
// rest starts there.
std::optional<BallFilter::Sighting> BallFilter::recent_rest(Time t) const {
  if (rest_sighting_ &&
      rate_.seconds(t - rest_sighting_->time) <= config_.reset_velocity_window_s) {
    return rest_sighting_;
  }
  return std::nullopt;
}

void BallFilter::restart_sliding(double event_s, const std::optional<Sighting>& origin) {
  slide_event_s_ = event_s;
  kick_origin_ = origin;
  state_.phase = {BallPhase::kSliding, 0.0};
  refine_slide();
}

// While sliding, the speed at which sliding started is the current speed plus what sliding
// has taken since the kick: the updates after a kick know the speed much better than the
// difference of two sightings that straddle it. From a known origin the time tau since the
// kick follows from the distance covered, d = s tau + a tau^2 / 2, and is at most the time
// since the ball was seen there.
void BallFilter::refine_slide() {
  if (state_.phase.phase != BallPhase::kSliding) return;
  const double now_s = rate_.seconds(state_.time);
  if (now_s - slide_event_s_ > config_.slide_refine_s) return;
  const double a = config_.slide_decel_mps2;
  const double s = vel_of(state_.x).norm();
  if (kick_origin_) {
    const double d = (pos_of(state_.x) - kick_origin_->pos_m).norm();
    const double tau = (std::sqrt(s * s + 2.0 * a * d) - s) / a;
    slide_event_s_ = std::max(now_s - tau, rate_.seconds(kick_origin_->time));
  }
  state_.phase.slide_start_speed_mps = s + a * std::max(0.0, now_s - slide_event_s_);
}

// Paper, section 6.3: unseen shortly after being seen at a robot's front, the ball is on its
// dribbler. The nearest such robot takes it, the first in the view on a tie.
void BallFilter::try_hold(Time t, const RobotsView& robots) {
  // A ball lost for a while is not where it was last seen: no robot can be on it there.
  if (rate_.seconds(t - last_seen_) > config_.lost_s) return;
  const Vec2 ball = pos_of(last_seen_x_);
  const Vec2 ball_vel = vel_of(last_seen_x_);
  std::optional<ViewedRobot> best;
  Vec2 best_bearing;
  double best_d = config_.dribbler_capture_m;
  for (const ViewedRobot& r : robots.robots()) {
    const Vec2 off = ball - r.pos_m;
    const double n = off.norm();
    const Vec2 bearing = n > 0.0 ? off / n : Vec2{1.0, 0.0};
    const double d = (ball - dribbler_point(r, bearing)).norm();
    const bool leaving = (ball_vel - r.vel_mps).dot(bearing) > config_.dribbler_leaving_speed_mps;
    if (d > best_d || (best && d == best_d) || leaving) continue;
    best = r;
    best_bearing = bearing;
    best_d = d;
  }
  if (!best) return;
  holder_ = Holder{best->who, best_bearing};
  hold(state_, *best);
}

// ---- Belief -----------------------------------------------------------------------------

BallBelief BallFilter::belief(Time now, const RobotsView& robots) const {
  BallBelief b;
  if (!valid_) return b;
  const State s = propagate(state_, now, robots);
  b.valid = true;
  b.pos_m = pos_of(s.x);
  b.vel_mps = vel_of(s.x);
  b.pos_cov_m2 = {s.P(0, 0), s.P(0, 1), s.P(1, 1)};
  b.vel_cov_m2ps2 = {s.P(2, 2), s.P(2, 3), s.P(3, 3)};
  b.seen = seen_;
  b.age_s = rate_.seconds(std::max<std::int64_t>(0, now - last_seen_));
  if (holder_ && robots.find(holder_->who)) b.on_dribbler_of = holder_->who;
  return b;
}

}  // namespace stp::tracking

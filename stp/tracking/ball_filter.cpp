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
                       sim::wire::TickRate rate, std::optional<BallWalls> walls)
    : config_(config), body_(body), rate_(rate), walls_(walls) {}

// A sliver's centroid is off the ball's centre by up to about half a radius: the noise grows
// with the hidden fraction. Detections without a confidence (1) are whole balls.
Mat<2> BallFilter::measurement_noise(double confidence) const {
  const double hidden = 1.0 - std::clamp(confidence, 0.0, 1.0);
  const double sd = config_.measurement_std_m + config_.occluded_std_m * hidden;
  return Vec<2>(sd * sd, sd * sd).asDiagonal();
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
  const WallStep walled =
      walls_ ? advance_ball_in_walls(s.x, s.phase, dt, config_, *walls_, rate_.seconds(1))
             : WallStep{advance_ball(s.x, s.phase, dt, config_)};
  const BallStep& step = walled.step;
  const bool near = near_robot(pos_of(s.x), robots) || near_robot(pos_of(step.x), robots);
  const double q = near                                   ? config_.near_robot_noise_m2ps3
                   : s.phase.phase == BallPhase::kSliding ? config_.sliding_noise_m2ps3
                                                          : config_.rolling_noise_m2ps3;
  s.P = (step.F * s.P * step.F.transpose()).eval();
  add_white_accel_noise<4>(s.P, 0, 2, q, dt);
  add_white_accel_noise<4>(s.P, 1, 3, q, dt);
  if (walled.bounced) {
    // The restitution and the moment of the bounce are known only so well.
    const double sd = config_.wall_bounce_speed_std_mps;
    s.P.bottomRightCorner<2, 2>() += sd * sd * Eigen::Matrix2d::Identity();
    s.bounce_s = rate_.seconds(s.time) + walled.bounce_after_s;
  } else if (s.phase.phase == BallPhase::kSliding && step.phase.phase == BallPhase::kRolling) {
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

void BallFilter::update(Time t, std::span<const sim::wire::BallDetection> candidates,
                        const RobotsView& robots, TrackingDiagnostics& diagnostics) {
  if (!valid_) {
    if (!candidates.empty()) acquire(t, candidates.front().pos_m, candidates.front().confidence);
    return;
  }
  if (holder_ && !robots.find(holder_->who)) holder_.reset();  // its robot is no longer tracked
  previous_frame_ = state_.time;
  state_ = propagate(state_, t, robots);
  if (state_.bounce_s && *state_.bounce_s > slide_event_s_) {
    // A wall bounce since the last frame: sliding restarted then, from no known origin.
    slide_event_s_ = *state_.bounce_s;
    kick_origin_.reset();
  }

  std::optional<Innovation<2>> best;
  const sim::wire::BallDetection* best_d = nullptr;
  for (const sim::wire::BallDetection& d : candidates) {
    const Innovation<2> inn = innovation_of(d.pos_m, d.confidence);
    if (inn.mahalanobis2 <= config_.gate_chi2 && (!best || inn.mahalanobis2 < best->mahalanobis2)) {
      best = inn;
      best_d = &d;
    }
  }
  if (best) {
    accept(t, best_d->pos_m, best_d->confidence, *best, robots, diagnostics);
  } else if (!candidates.empty()) {
    reject(t, candidates.front(), robots, diagnostics);
  } else {
    seen_ = false;
    if (!holder_) try_hold(t, robots);
  }
}

Innovation<2> BallFilter::innovation_of(Vec2 z, double confidence) const {
  return innovation<4, 2>(state_.P, Vec<2>(z.x - state_.x(0), z.y - state_.x(1)),
                          measurement_noise(confidence));
}

void BallFilter::acquire(Time t, Vec2 z, double confidence) {
  restart_at_rest(t, z, confidence);
  valid_ = true;
}

// A newly seen ball, or one whose sighting no physical motion explains: at the sighting, at
// rest, its velocity uncertain enough for the next frames to find a moving ball's.
void BallFilter::restart_at_rest(Time t, Vec2 z, double confidence) {
  const double v = config_.initial_velocity_std_mps * config_.initial_velocity_std_mps;
  const Mat<2> R = measurement_noise(confidence);
  state_.x << z.x, z.y, 0.0, 0.0;
  state_.P = Vec<4>(R(0, 0), R(1, 1), v, v).asDiagonal();
  state_.phase = {BallPhase::kRolling, 0.0};
  state_.time = t;
  state_.bounce_s.reset();
  holder_.reset();
  kick_origin_.reset();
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

void BallFilter::accept(Time t, Vec2 z, double confidence, const Innovation<2>& inn,
                        const RobotsView& robots, TrackingDiagnostics& diagnostics) {
  const Vec2 vel_before = vel_of(state_.x);
  const std::optional<Sighting> previous = last_sighting_;
  const std::optional<Sighting> origin = recent_rest(t);
  correct<4, 2>(state_.x, state_.P, inn);
  if (vel_of(state_.x).norm() > config_.max_speed_mps) {
    // Inside the gate of a wide prediction (a ball unseen for long), but no ball moves this
    // fast: the ball is somewhere else than the estimate said, and it is here.
    ++diagnostics.ball_resets;
    restart_at_rest(t, z, confidence);
    return;
  }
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

void BallFilter::reject(Time t, const sim::wire::BallDetection& d, const RobotsView& robots,
                        TrackingDiagnostics& diagnostics) {
  ++diagnostics.ball_outliers;
  const Vec2 z = d.pos_m;
  const bool lost = rate_.seconds(t - last_seen_) > config_.lost_s;
  if (holder_) {
    // Seen away from the dribbler that held it: kicked or released from the bar at the
    // previous frame, or, when no kick explains the sighting, never on that bar at all (beside
    // the robot, hidden by its edge) or placed elsewhere by the referee.
    std::optional<Sighting> on_bar;
    if (const std::optional<ViewedRobot> robot = robots.find(holder_->who)) {
      on_bar = kicked_from(*robot, t, z);
    }
    if (on_bar && vel_of(state_.x).norm() < config_.kick_from_rest_speed_mps)
      rest_sighting_ = on_bar;
    ++diagnostics.ball_resets;
    reset(t, z, d.confidence, on_bar);
    return;
  }
  const bool kick_zone =
      near_robot(pos_of(state_.x), robots) || near_robot(pos_of(last_seen_x_), robots);
  if (kick_zone || lost) {
    ++diagnostics.ball_resets;
    const bool contact = !lost && last_sighting_ && explained_by_contact(t, z, robots);
    reset(t, z, d.confidence, contact ? last_sighting_ : std::nullopt);
    return;
  }
  if (pending_) {
    const double dt = rate_.seconds(t - pending_->time);
    const bool agrees =
        dt > 0.0 && dt <= config_.reset_velocity_window_s &&
        (z - pending_->pos_m).norm() <= config_.max_speed_mps * dt + config_.reset_margin_m;
    if (agrees) {
      ++diagnostics.ball_resets;
      reset(t, z, d.confidence, pending_);
      return;
    }
  }
  pending_ = Sighting{z, t};
  seen_ = false;
}

// Where a ball seen at z at t left the dribbler of `robot` that held it, if a kick or a release
// explains the sighting: from the dribbler bar at the previous frame, at most a kick faster
// than the robot, and (when faster than a release) away from its front within the kick cone.
// An own robot's front is along its heading; an opponent's is not known, and is taken toward
// the sighting (the bearing kept while it held the ball drifts as it turns).
std::optional<BallFilter::Sighting> BallFilter::kicked_from(const ViewedRobot& robot, Time t,
                                                            Vec2 z) const {
  const Vec2 out = z - robot.pos_m;
  const double gap_s = rate_.seconds(t - previous_frame_);
  if (out.norm() <= 0.0 || gap_s <= 0.0) return std::nullopt;
  const Vec2 front = robot.theta_rad ? Vec2{std::cos(*robot.theta_rad), std::sin(*robot.theta_rad)}
                                     : out / out.norm();
  const Vec2 bar = robot.pos_m + front * body_.dribbler_offset_m();
  const Vec2 relative = (z - bar) / gap_s - robot.vel_mps;
  const double speed = relative.norm();
  if (speed > config_.max_kick_speed_mps) return std::nullopt;
  if (speed > config_.kick_from_rest_speed_mps &&
      relative.dot(front) < std::cos(config_.kick_cone_rad) * speed) {
    return std::nullopt;
  }
  return Sighting{bar, previous_frame_};
}

// Whether a robot near the ball could have sent it from the last sighting to z: a kick gives
// at most max_kick_speed_mps relative to the robot, and a bounce off it no more relative speed
// than the ball brought (the restitution is below 1).
bool BallFilter::explained_by_contact(Time t, Vec2 z, const RobotsView& robots) const {
  const double gap_s = rate_.seconds(t - last_sighting_->time);
  if (gap_s <= 0.0) return false;
  const Vec2 v = (z - last_sighting_->pos_m) / gap_s;
  const Vec2 v_before = vel_of(last_seen_x_);
  const double d2 = config_.near_robot_distance_m * config_.near_robot_distance_m;
  for (const ViewedRobot& r : robots.robots()) {
    const bool near = (pos_of(state_.x) - r.pos_m).squared_norm() < d2 ||
                      (pos_of(last_seen_x_) - r.pos_m).squared_norm() < d2;
    const double bound = std::max(config_.max_kick_speed_mps, (v_before - r.vel_mps).norm());
    if (near && (v - r.vel_mps).norm() <= bound) return true;
  }
  return false;
}

// Starts again at the measurement. With a recent earlier sighting the velocity is the
// difference of the two (low if a kick fell between them; the next frames correct it, the
// velocity's uncertainty being large) and the ball slides from a kick or contact half-way
// between them. Without a recent sighting, or when the difference is faster than any ball
// moves, the ball starts at rest, rolling, as a newly seen one.
void BallFilter::reset(Time t, Vec2 z, double confidence, const std::optional<Sighting>& previous) {
  const double gap_s = previous ? rate_.seconds(t - previous->time) : 0.0;
  const bool recent = previous && gap_s > 0.0 && gap_s <= config_.reset_velocity_window_s;
  const Vec2 v = recent ? (z - previous->pos_m) / gap_s : Vec2{};
  const bool possible = v.norm() <= config_.max_speed_mps;
  if (!recent || !possible) {
    restart_at_rest(t, z, confidence);
    return;
  }
  const double sd = config_.reset_velocity_std_mps;
  const Mat<2> R = measurement_noise(confidence);
  const std::optional<Sighting> origin = recent_rest(t);
  state_.x << z.x, z.y, v.x, v.y;
  state_.P = Vec<4>(R(0, 0), R(1, 1), sd * sd, sd * sd).asDiagonal();
  state_.phase = {BallPhase::kRolling, 0.0};
  state_.time = t;
  state_.bounce_s.reset();
  holder_.reset();
  mark_seen(t, z);
  restart_sliding(rate_.seconds(t) - 0.5 * gap_s, origin);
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

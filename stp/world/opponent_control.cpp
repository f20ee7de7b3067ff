// Whether an opponent has taken the ball; see opponent_control.h for the rule.
#include "stp/world/opponent_control.h"

#include <cmath>

#include "sim/wire/angle.h"

namespace stp::world {

std::optional<int> OpponentControlTracker::raw(const Belief& b) const {
  if (!b.ball.valid || b.game.run != RunState::kRunning) return std::nullopt;
  if (b.ball.on_dribbler_of) {
    // Tracking's occlusion model says whose dribbler hides the ball; on ours it is ours, however
    // near an opponent its estimate sits.
    if (b.ball.on_dribbler_of->side == tracking::Side::kOwn) return std::nullopt;
    return b.ball.on_dribbler_of->id;
  }
  const BallProximity& p = b.proximity;
  if (!p.closest_opponent_track) return std::nullopt;
  const Opponent* o = b.opponent(*p.closest_opponent_track);
  if (o == nullptr) return std::nullopt;
  const double d = p.closest_opponent_m;
  if (p.closest_own_id && p.closest_own_m < d + config_.lead_m) return std::nullopt;
  if (d > config_.drive_m) return std::nullopt;
  if ((b.ball.vel_mps - o->vel_mps).norm() > config_.with_mps) return std::nullopt;
  if (d <= config_.contact_m) return o->track_id;
  const double speed = o->vel_mps.norm();
  if (speed < config_.drive_speed_mps) return std::nullopt;
  const Vec2 to_ball = b.ball.pos_m - o->pos_m;
  const double off = std::abs(sim::wire::wrap_angle(std::atan2(to_ball.y, to_ball.x) -
                                                    std::atan2(o->vel_mps.y, o->vel_mps.x)));
  return off <= config_.facing_rad ? std::optional<int>(o->track_id) : std::nullopt;
}

const OpponentControl& OpponentControlTracker::update(const Belief& b) {
  const std::optional<int> now = raw(b);
  if (now) {
    // A run goes on while frames keep coming within release_s (a bobble does not restart it).
    if (!run_since_ || !last_raw_ || b.seconds_since(*last_raw_) > config_.release_s + 1e-9) {
      run_since_ = b.time;
    }
    run_track_ = now;
    last_raw_ = b.time;
  } else if (last_raw_ && b.seconds_since(*last_raw_) > config_.release_s + 1e-9) {
    run_since_.reset();
    run_track_.reset();
    last_raw_.reset();
  }
  if (!run_since_) {
    state_ = OpponentControl{};
    return state_;
  }
  const bool held = b.seconds_since(*run_since_) + 1e-9 >= config_.gain_s;
  state_.held = held;
  state_.track = held ? run_track_ : std::nullopt;
  state_.since = held ? run_since_ : std::nullopt;
  return state_;
}

}  // namespace stp::world

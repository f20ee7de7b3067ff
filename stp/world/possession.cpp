// Ball possession with hysteresis and a hold time; see possession.h for the rule.
#include "stp/world/possession.h"

namespace stp::world {

const char* to_string(BallOwner o) {
  switch (o) {
    case BallOwner::kLoose:
      return "loose";
    case BallOwner::kOurs:
      return "ours";
    case BallOwner::kTheirs:
      return "theirs";
  }
  return "unknown";
}

namespace {

// The speed of the ball relative to a robot's velocity.
double relative_speed(const Belief& b, Vec2 robot_vel) {
  return (b.ball.vel_mps - robot_vel).norm();
}

}  // namespace

BallOwner PossessionTracker::raw_owner(const Belief& b) const {
  if (!b.ball.valid) return BallOwner::kLoose;
  if (b.ball.on_dribbler_of) {
    return b.ball.on_dribbler_of->side == tracking::Side::kOwn ? BallOwner::kOurs
                                                               : BallOwner::kTheirs;
  }
  const BallProximity& p = b.proximity;
  const double ours_m = p.closest_own_id ? p.closest_own_m : kNeverS;
  const double theirs_m = p.closest_opponent_track ? p.closest_opponent_m : kNeverS;

  const auto holds = [&](double mine, double other) {
    return mine <= config_.leave_m && !(other + config_.lead_m < mine);
  };
  const auto claims = [&](double mine, double other, Vec2 robot_vel) {
    return mine <= config_.enter_m && mine + config_.lead_m <= other &&
           relative_speed(b, robot_vel) <= config_.max_claim_speed_mps;
  };

  bool ours = false;
  if (p.closest_own_id) {
    const OwnRobot* r = b.robot(*p.closest_own_id);
    ours = state_.owner == BallOwner::kOurs ? holds(ours_m, theirs_m)
                                            : claims(ours_m, theirs_m, r ? r->vel_mps : Vec2{});
  }
  bool theirs = false;
  if (p.closest_opponent_track) {
    const Opponent* o = b.opponent(*p.closest_opponent_track);
    theirs = state_.owner == BallOwner::kTheirs ? holds(theirs_m, ours_m)
                                                : claims(theirs_m, ours_m, o ? o->vel_mps : Vec2{});
  }
  if (ours && theirs) return state_.owner;  // only the holder can be in both; it keeps the ball
  if (ours) return BallOwner::kOurs;
  if (theirs) return BallOwner::kTheirs;
  return BallOwner::kLoose;
}

const PossessionState& PossessionTracker::update(const Belief& b) {
  const BallOwner raw = raw_owner(b);
  if (raw == state_.owner) {
    candidate_ = raw;
  } else {
    if (raw != candidate_) {
      candidate_ = raw;
      candidate_since_ = b.time;
    }
    if (b.seconds_since(candidate_since_) + 1e-9 >= config_.hold_s) state_.owner = raw;
  }

  // Which robot: the tracker's dribbler robot, else the closest of the owning side.
  state_.our_robot.reset();
  state_.their_robot.reset();
  const std::optional<tracking::RobotRef>& held = b.ball.on_dribbler_of;
  if (state_.owner == BallOwner::kOurs) {
    state_.our_robot = held && held->side == tracking::Side::kOwn ? std::optional<int>(held->id)
                                                                  : b.proximity.closest_own_id;
    state_.last_ours = b.time;
  } else if (state_.owner == BallOwner::kTheirs) {
    state_.their_robot = held && held->side == tracking::Side::kOpponent
                             ? std::optional<int>(held->id)
                             : b.proximity.closest_opponent_track;
    state_.last_theirs = b.time;
  }
  state_.since_ours_s = state_.last_ours ? b.seconds_since(*state_.last_ours) : kNeverS;
  state_.since_theirs_s = state_.last_theirs ? b.seconds_since(*state_.last_theirs) : kNeverS;
  return state_;
}

}  // namespace stp::world

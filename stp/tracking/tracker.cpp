// The tracking module's frame loop; see tracker.h.
#include "stp/tracking/tracker.h"

#include <cmath>
#include <utility>

namespace stp::tracking {

namespace {

using sim::wire::Time;
using sim::wire::Vec2;

// Vision reports the best few ball candidates; more than this in one frame is noise.
constexpr int kMaxBallCandidates = 8;

bool finite(Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

template <std::size_t... I>
std::array<OwnRobotFilter, sizeof...(I)> make_own_filters(const TrackerConfig& config,
                                                          sim::wire::TickRate rate,
                                                          const sim::wire::FieldGeometry& field,
                                                          std::index_sequence<I...>) {
  return {((void)I, OwnRobotFilter(config.own, rate, field, config.body))...};
}

}  // namespace

Tracker::Tracker(const TrackerConfig& config, sim::wire::TickRate rate,
                 const sim::wire::FieldGeometry& field)
    : config_(config),
      rate_(rate),
      own_(make_own_filters(config, rate, field, std::make_index_sequence<kMaxOwnRobots>{})),
      opponents_(config.opponents, rate),
      ball_(config.ball, config.body, rate, ball_walls(field, config.body.ball_radius_m)) {}

UpdateStatus Tracker::update(const sim::wire::DetectionFrame& frame) {
  if (last_capture_ && frame.capture_time <= *last_capture_) {
    ++diagnostics_.stale_frames;
    return UpdateStatus::kStale;
  }
  ++diagnostics_.frames;
  update_own(frame);        // by id, each robot on its own
  update_opponents(frame);  // association without ids
  update_ball(frame);       // last: it needs every robot at the capture time
  last_capture_ = frame.capture_time;
  return UpdateStatus::kIncorporated;
}

void Tracker::update_own(const sim::wire::DetectionFrame& frame) {
  std::array<std::optional<PoseMeasurement>, kMaxOwnRobots> z{};
  for (const sim::wire::RobotDetection& d : frame.own) {
    if (!finite(d.pos_m) || (d.theta_rad && !std::isfinite(*d.theta_rad))) {
      ++diagnostics_.nan_detections;
      continue;
    }
    if (!d.id || *d.id < 0 || *d.id >= kMaxOwnRobots || !d.theta_rad) {
      ++diagnostics_.unknown_ids;
      continue;
    }
    std::optional<PoseMeasurement>& slot = z[static_cast<std::size_t>(*d.id)];
    if (slot) {
      ++diagnostics_.duplicate_ids;  // vision lists the better fit first
      continue;
    }
    slot = PoseMeasurement{d.pos_m, *d.theta_rad};
  }
  for (std::size_t id = 0; id < own_.size(); ++id) {
    own_[id].update(frame.capture_time, z[id], diagnostics_);
  }
}

void Tracker::update_opponents(const sim::wire::DetectionFrame& frame) {
  std::array<Vec2, kMaxOpponentTracks> detections;
  std::size_t n = 0;
  for (const sim::wire::RobotDetection& d : frame.opponents) {
    if (!finite(d.pos_m)) {
      ++diagnostics_.nan_detections;
    } else if (n < detections.size()) {
      detections[n++] = d.pos_m;
    } else {
      ++diagnostics_.overflow_detections;
    }
  }
  opponents_.update(frame.capture_time, {detections.data(), n}, diagnostics_);
}

void Tracker::update_ball(const sim::wire::DetectionFrame& frame) {
  std::array<sim::wire::BallDetection, kMaxBallCandidates> candidates;
  std::size_t n = 0;
  for (const sim::wire::BallDetection& b : frame.balls) {
    if (!finite(b.pos_m) || !std::isfinite(b.confidence)) {
      ++diagnostics_.nan_detections;
    } else if (n < candidates.size()) {
      candidates[n++] = b;
    } else {
      ++diagnostics_.overflow_detections;
    }
  }
  const Robots robots = robots_at(frame.capture_time);
  ball_.update(frame.capture_time, {candidates.data(), n}, robots.view, diagnostics_);
}

bool Tracker::record_command(const sim::wire::RadioPacket& packet, Time sent) {
  const bool usable = packet.robot_id >= 0 && packet.robot_id < kMaxOwnRobots &&
                      std::isfinite(packet.vx_mps) && std::isfinite(packet.vy_mps) &&
                      std::isfinite(packet.omega_radps);
  if (!usable || !own_[static_cast<std::size_t>(packet.robot_id)].record_command(packet, sent)) {
    ++diagnostics_.rejected_commands;
    return false;
  }
  return true;
}

Tracker::Robots Tracker::robots_at(Time t) const {
  Robots r;
  for (std::size_t id = 0; id < own_.size(); ++id) {
    if (!own_[id].valid()) continue;
    const OwnRobotBelief b = own_[id].belief(static_cast<int>(id), t);
    r.own[static_cast<std::size_t>(r.own_count++)] = b;
    r.view.add({{Side::kOwn, b.id}, b.pos_m, b.vel_mps, b.omega_radps, b.theta_rad});
  }
  r.opponents = opponents_.beliefs(t);
  for (const OpponentBelief& o : r.opponents.view()) {
    r.view.add({{Side::kOpponent, o.track_id}, o.pos_m, o.vel_mps, 0.0, std::nullopt});
  }
  return r;
}

TrackedWorld Tracker::belief(Time now) const {
  const Robots robots = robots_at(now);
  TrackedWorld w;
  w.time = now;
  w.last_capture = last_capture_;
  w.own.assign(robots.own.begin(), robots.own.begin() + robots.own_count);
  const std::span<const OpponentBelief> opponents = robots.opponents.view();
  w.opponents.assign(opponents.begin(), opponents.end());
  w.ball = ball_.belief(now, robots.view);
  w.diagnostics = diagnostics_;
  return w;
}

}  // namespace stp::tracking

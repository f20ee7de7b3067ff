// The robots as the ball filter needs them at one instant: where they are, how they move and,
// for own robots, where their front (kicker and dribbler) points. The ball filter uses them
// for its near-robot process noise, for kick detection and to put an unseen ball on a
// dribbler (paper, section 6.3). A fixed-capacity plain value, rebuilt for every frame.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "sim/wire/vec2.h"
#include "stp/tracking/tracked_world.h"

namespace stp::tracking {

// Own robot ids 0..kMaxOwnRobots-1 (the default pattern set names eight) and at most this
// many opponent tracks (five robots and room for spurious detections).
inline constexpr int kMaxOwnRobots = 16;
inline constexpr int kMaxOpponentTracks = 10;

struct ViewedRobot {
  RobotRef who;
  sim::wire::Vec2 pos_m;
  sim::wire::Vec2 vel_mps;
  double omega_radps = 0.0;
  std::optional<double> theta_rad;  // own robots only: opponents' orientation is unknown
};

class RobotsView {
 public:
  void add(const ViewedRobot& robot) {
    if (count_ < kCapacity) robots_[static_cast<std::size_t>(count_++)] = robot;
  }
  std::span<const ViewedRobot> robots() const {
    return {robots_.data(), static_cast<std::size_t>(count_)};
  }
  std::optional<ViewedRobot> find(RobotRef who) const {
    for (const ViewedRobot& r : robots()) {
      if (r.who == who) return r;
    }
    return std::nullopt;
  }

 private:
  static constexpr int kCapacity = kMaxOwnRobots + kMaxOpponentTracks;
  std::array<ViewedRobot, kCapacity> robots_{};
  int count_ = 0;
};

}  // namespace stp::tracking

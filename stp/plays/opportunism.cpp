// Play opportunism; see opportunism.h.
#include "stp/plays/opportunism.h"

#include <array>
#include <cmath>

#include "sim/wire/angle.h"
#include "stp/tactics/tactic_geometry.h"

namespace stp::plays {

using sim::wire::Vec2;

const char* to_string(Opportunity o) { return o == Opportunity::kShoot ? "shoot" : "clear"; }

namespace {

bool heading_inside(double heading, const eval::AngleInterval& interval, double margin) {
  // Directions are compared modulo 2 pi: bring the heading next to the interval's centre.
  const double d = sim::wire::wrap_angle(heading - interval.centre_rad());
  return std::abs(d) <= interval.width_rad() / 2 - margin;
}

std::optional<OpportunityChance> chance_for(const world::Belief& belief,
                                            const world::OwnRobot& robot,
                                            const OpportunismConfig& config) {
  const Vec2 kicker = tactics::kicker_point(robot, belief.ball_radius_m);
  const bool held = belief.ball.on_dribbler_of &&
                    belief.ball.on_dribbler_of->side == tracking::Side::kOwn &&
                    belief.ball.on_dribbler_of->id == robot.id;
  if (!held && (belief.ball.pos_m - kicker).norm() > config.ball_gap_m) return std::nullopt;
  tactics::ObstacleFilter others;
  others.skip_own_id = robot.id;
  const auto obstacles = tactics::robot_circles(belief, others, belief.ball_radius_m);
  const std::optional<eval::AimResult> shot =
      eval::aim(belief.ball.pos_m, tactics::their_goal_mouth(belief), obstacles, config.aim);
  if (shot && shot->score >= config.min_shot_score &&
      heading_inside(robot.theta_rad, shot->interval, config.heading_margin_rad)) {
    return OpportunityChance{robot.id, Opportunity::kShoot, shot->score};
  }
  if (belief.ball.pos_m.x < config.clear_zone_x_m &&
      std::abs(robot.theta_rad) <= config.clear_max_heading_rad) {
    return OpportunityChance{robot.id, Opportunity::kClear, 1.0};
  }
  return std::nullopt;
}

}  // namespace

std::optional<OpportunityChance> find_opportunity(const world::Belief& belief,
                                                  std::span<const int> robots,
                                                  const OpportunismConfig& config) {
  if (!config.enabled || !belief.ball.valid) return std::nullopt;
  if (belief.game.run != world::RunState::kRunning) return std::nullopt;
  for (int id : robots) {
    const world::OwnRobot* robot = belief.robot(id);
    if (robot == nullptr) continue;
    if (auto c = chance_for(belief, *robot, config)) return c;
  }
  return std::nullopt;
}

std::optional<OpportunityChance> OpportunityMonitor::update(const world::Belief& belief,
                                                            std::span<const int> robots) {
  const double now = belief.time_s();
  if (belief.game.run != world::RunState::kRunning) {
    current_.reset();
    return current_;
  }
  std::optional<OpportunityChance> found = find_opportunity(belief, robots, config_);
  // The robot already taking a chance keeps it while it holds, before any other robot's.
  if (current_) {
    const std::array<int, 1> self{current_->robot_id};
    if (auto same = find_opportunity(belief, self, config_)) found = same;
  }
  if (found) {
    current_ = found;
    last_seen_s_ = now;
  } else if (current_ && now - last_seen_s_ > config_.hold_s) {
    current_.reset();
  }
  return current_;
}

}  // namespace stp::plays

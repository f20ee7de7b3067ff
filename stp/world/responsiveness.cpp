// Robots that no longer answer their commands; see responsiveness.h.
#include "stp/world/responsiveness.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::world {

namespace {

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

Responsiveness::RobotState& Responsiveness::state(int id) {
  for (RobotState& s : robots_)
    if (s.id == id) return s;
  robots_.push_back({id, {}, false});
  return robots_.back();
}

bool Responsiveness::responsive(int id) const {
  for (const RobotState& s : robots_)
    if (s.id == id) return !s.unresponsive;
  return true;
}

sim::wire::RadioPacket Responsiveness::probe(int id) const {
  sim::wire::RadioPacket p;
  p.robot_id = id;
  p.omega_radps = config_.probe_radps;
  return p;
}

// Something within clear_m of the robot's edge on the side of `direction` (a unit vector): a
// wall, or a robot whose centre lies ahead of this one's.
bool Responsiveness::blocked(const Belief& belief, const OwnRobot& robot, Vec2 direction) const {
  const double r = belief.robot_radius_m, reach = r + config_.clear_m;
  const Vec2 p = robot.pos_m;
  if (direction.x > 0 && p.x + reach > belief.field.half_length()) return true;
  if (direction.x < 0 && p.x - reach < -belief.field.half_length()) return true;
  if (direction.y > 0 && p.y + reach > belief.field.half_width()) return true;
  if (direction.y < 0 && p.y - reach < -belief.field.half_width()) return true;
  const auto near_ahead = [&](Vec2 q) {
    const Vec2 d = q - p;
    return d.norm() < 2 * r + config_.clear_m && d.dot(direction) > 0;
  };
  for (const OwnRobot& o : belief.own)
    if (o.id != robot.id && near_ahead(o.pos_m)) return true;
  for (const Opponent& o : belief.opponents)
    if (near_ahead(o.pos_m)) return true;
  return false;
}

// Over the window: what the commands asked for against what the robot did. On the frames of
// play of healthy robots, "moved less than a quarter of what it was told" happens (a robot
// slowing onto its target, a turn lagging by the latency), so a robot counts as not answering
// only when it is frozen: it moved less than kFrozenM and turned less than kFrozenRad over the
// whole window while told to drive or turn. A spin counts only when the robot itself turned by
// more than spin_error_rad, the wrong amount.
constexpr double kFrozenM = 0.005;  // five times the tracking noise of a standing robot
constexpr double kFrozenRad = 0.05;
constexpr double kJumpM = 0.2;  // a robot carried (half time, a placement): start afresh
constexpr double kJumpRad = 1.0;
constexpr double kSpinToldFraction = 0.25;

void Responsiveness::judge(RobotState& s, const Belief& belief, const OwnRobot& robot) {
  double span = 0.0, told_rad = 0.0, turned = 0.0;
  Vec2 told_m;
  for (std::size_t i = 1; i < s.window.size(); ++i) {
    span += s.window[i].dt_s;
    told_m += s.window[i].told_m;
    told_rad += s.window[i].told_rad;
    turned += wrap(s.window[i].theta_rad - s.window[i - 1].theta_rad);
  }
  if (span < config_.window_s) return;
  const double moved = (s.window.back().pos_m - s.window.front().pos_m).norm();
  const double told_dist = told_m.norm();
  // A healthy robot lags its turn commands (the latency, the servo's bounded acceleration), by
  // more than a radian over the window when they swing fast; a stuck spin turns the robot one
  // way while it is told to turn much less, or the other way.
  const bool spins =
      std::abs(turned) > config_.spin_error_rad &&
      std::abs(turned - told_rad) > config_.spin_error_rad &&
      (turned * told_rad < 0 || std::abs(told_rad) < kSpinToldFraction * std::abs(turned));
  if (s.unresponsive) {
    const bool answers =
        !spins && turned * told_rad >= config_.answer_fraction * told_rad * told_rad;
    if (answers) s.unresponsive = false;
    return;
  }
  const bool frozen = moved < kFrozenM && std::abs(turned) < kFrozenRad;
  // Frozen is judged against a margin over the thresholds: on seed-1 matches a healthy robot
  // creeping onto its target stood within kFrozenM while told 0.04 m and 0.29 rad.
  const bool told_drive =
      told_dist >= 1.5 * config_.min_drive_m && !blocked(belief, robot, told_m / told_dist);
  const bool told_turn = std::abs(told_rad) >= 2 * config_.min_turn_rad;
  // A spin alone does not take a robot out: over 60 s tournament matches healthy robots lagging
  // fast turn commands were taken for spinning ones. Only a frozen robot is taken out.
  s.unresponsive = frozen && (told_drive || told_turn);
}

void Responsiveness::update(const Belief& belief, const std::vector<sim::wire::RadioPacket>& sent) {
  for (const sim::wire::RadioPacket& packet : sent) {
    const OwnRobot* robot = belief.robot(packet.robot_id);
    if (robot == nullptr) continue;
    RobotState& s = state(packet.robot_id);
    // The packet was sent on the previous frame and acted over the time since.
    const Vec2 told = Vec2{packet.vx_mps, packet.vy_mps}.rotated(robot->theta_rad);
    if (!s.window.empty() &&
        ((robot->pos_m - s.window.back().pos_m).norm() > kJumpM ||
         std::abs(wrap(robot->theta_rad - s.window.back().theta_rad)) > kJumpRad))
      s.window.clear();
    s.window.push_back({belief.dt_s, robot->pos_m, robot->theta_rad, told * belief.dt_s,
                        packet.omega_radps * belief.dt_s});
    double span = 0.0;
    for (std::size_t i = 1; i < s.window.size(); ++i) span += s.window[i].dt_s;
    while (s.window.size() > 2 && span - s.window[1].dt_s >= config_.window_s) {
      span -= s.window[1].dt_s;
      s.window.pop_front();
    }
    const bool was = s.unresponsive;
    judge(s, belief, *robot);
    if (s.unresponsive != was) s.window.clear();  // the next judgement is of the new commands
  }
}

}  // namespace stp::world

// Constructed beliefs for the skill tests: our robot 1 and a ball, the game running, the team
// frame (attack +x), 240 Hz ticks and 30 Hz frames (8 ticks a frame), no noise.
#pragma once

#include <cstdint>
#include <optional>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/skills/skill_request.h"
#include "stp/world/belief.h"

namespace stp::skills::test {

using sim::wire::Vec2;

inline constexpr int kId = 1;
inline constexpr double kFront = 0.075;
inline constexpr double kBallR = 0.0215;
inline constexpr double kTouch = kFront + kBallR;  // robot centre to the touching ball's centre
inline constexpr std::int64_t kTicksPerFrame = 8;

inline world::Belief belief_with(Vec2 robot, double theta_rad, std::optional<Vec2> ball,
                                 Vec2 ball_vel = {}) {
  world::Belief b;
  b.time = sim::wire::Time{0};
  b.dt_s = 1.0 / 30;
  b.rate = sim::wire::TickRate{240};
  b.game.run = world::RunState::kRunning;
  world::OwnRobot r;
  r.id = kId;
  r.pos_m = robot;
  r.theta_rad = theta_rad;
  r.seen = true;
  b.own.push_back(r);
  if (ball) {
    b.ball.valid = true;
    b.ball.seen = true;
    b.ball.pos_m = *ball;
    b.ball.vel_mps = ball_vel;
  }
  return b;
}

// Where the ball's centre is when its surface is `gap` ahead of the front, `side` to the left.
inline Vec2 ball_at_front(Vec2 robot, double theta_rad, double gap, double side = 0.0) {
  return robot + Vec2{kTouch + gap, side}.rotated(theta_rad);
}

inline void next_frame(world::Belief& b, int frames = 1) {
  b.time = b.time + kTicksPerFrame * frames;
}

inline world::OwnRobot& robot_of(world::Belief& b) {
  return b.own.front();
}

inline SkillRequest move_ball(Vec2 target, KickMode kick, TacticKind tactic = TacticKind::kShoot) {
  SkillRequest r;
  r.machine = Machine::kMoveBall;
  r.params.tactic = tactic;
  r.params.target_m = target;
  r.params.kick = kick;
  return r;
}

inline world::Opponent opponent_at(int track_id, Vec2 pos) {
  world::Opponent o;
  o.track_id = track_id;
  o.pos_m = pos;
  o.seen = true;
  return o;
}

}  // namespace stp::skills::test

// A small builder of hand-drawn beliefs for the active tactics' tests: the default 2004 field
// (their goal mouth at x = 1.4 from y = -0.35 to 0.35), the game running, a ball, our robots and
// opponents, role bindings, and a decision stream; run() and estimate() call a tactic as the
// team would.
#pragma once

#include <cmath>
#include <numbers>

#include "sim/wire/random_stream.h"
#include "stp/tactics/tactic.h"
#include "stp/world/belief.h"

namespace stp::tactics::active_test {

constexpr double kPi = std::numbers::pi;
// Robot centre to ball centre with the ball on the kicker plate: 0.075 + 0.0215.
constexpr double kOnFront = 0.0965;
// A robot disc grown by the ball's radius, as the kick evaluations see it.
constexpr double kShotRadius = 0.09 + 0.0215;

struct Scene {
  world::Belief belief;
  RoleBindings roles;
  sim::wire::RandomStream rng{7, "active-tactics-test"};

  explicit Scene(Vec2 ball) {
    belief.game.run = world::RunState::kRunning;
    belief.ball.valid = true;
    belief.ball.seen = true;
    belief.ball.pos_m = ball;
  }
  Scene& ball_at(Vec2 p, Vec2 v = {}) {
    belief.ball.pos_m = p;
    belief.ball.vel_mps = v;
    return *this;
  }
  Scene& own(int id, Vec2 p, double theta = 0.0) {
    world::OwnRobot r;
    r.id = id;
    r.pos_m = p;
    r.theta_rad = theta;
    r.seen = true;
    belief.own.push_back(r);
    return *this;
  }
  Scene& move_own(int id, Vec2 p) {
    for (world::OwnRobot& r : belief.own)
      if (r.id == id) r.pos_m = p;
    return *this;
  }
  Scene& opponent(int track, Vec2 p) {
    world::Opponent o;
    o.track_id = track;
    o.pos_m = p;
    o.seen = true;
    belief.opponents.push_back(o);
    return *this;
  }
  Scene& move_opponent(int track, Vec2 p) {
    for (world::Opponent& o : belief.opponents)
      if (o.track_id == track) o.pos_m = p;
    return *this;
  }
  // Role n is robot `id` (pass <role>, shoot Deflect <role>).
  Scene& bind(int role, int id) {
    if (static_cast<int>(roles.role_robot.size()) <= role) roles.role_robot.resize(role + 1);
    roles.role_robot[role] = id;
    return *this;
  }
  Scene& game(world::RunState run, world::Restart restart = world::Restart::kNone,
              bool ours = false) {
    belief.game.run = run;
    belief.game.restart = restart;
    belief.game.restart_ours = ours;
    return *this;
  }

  TacticOutput run(Tactic& t, int id) { return t.run(TacticContext{belief, id, roles, rng}); }
  double estimate(const Tactic& t, int id) {
    return t.estimated_time_s(TacticContext{belief, id, roles, rng});
  }
};

// The direction from a to b.
inline double heading(Vec2 a, Vec2 b) {
  return std::atan2(b.y - a.y, b.x - a.x);
}

}  // namespace stp::tactics::active_test

// A small builder of team-frame beliefs for the world tests: a ball, own robots and opponents
// at a camera frame number (30 Hz frames at 240 Hz physics: 8 ticks a frame), with the
// proximity filled in as the WorldModel fills it.
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/world/belief.h"
#include "stp/world/world_model.h"

namespace stp::world::test {

inline constexpr int kTicksPerFrame = 8;

struct BeliefBuilder {
  Belief b;

  BeliefBuilder& ball(sim::wire::Vec2 p, sim::wire::Vec2 v = {}) {
    b.ball.valid = true;
    b.ball.seen = true;
    b.ball.pos_m = p;
    b.ball.vel_mps = v;
    return *this;
  }
  BeliefBuilder& no_ball() {
    b.ball = BallView{};
    return *this;
  }
  BeliefBuilder& own(int id, sim::wire::Vec2 p) {
    OwnRobot r;
    r.id = id;
    r.pos_m = p;
    r.seen = true;
    b.own.push_back(r);
    return *this;
  }
  BeliefBuilder& opponent(int track, sim::wire::Vec2 p) {
    Opponent o;
    o.track_id = track;
    o.pos_m = p;
    o.seen = true;
    b.opponents.push_back(o);
    return *this;
  }
  BeliefBuilder& game(const GameState& g) {
    b.game = g;
    return *this;
  }
  // Moves the ball, keeping everything else.
  BeliefBuilder& ball_at(sim::wire::Vec2 p) {
    b.ball.pos_m = p;
    return *this;
  }
  Belief at(int frame) const {
    Belief out = b;
    out.time = sim::wire::Time{static_cast<std::int64_t>(frame) * kTicksPerFrame};
    out.proximity = ball_proximity(out);
    return out;
  }
};

}  // namespace stp::world::test

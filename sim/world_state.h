// A moment of a match as plain values, from which a world can be started instead of from a
// scenario's placements: `arena branch` rebuilds one from a frame line of a match log
// (arena/batch/branch_state.h, docs/branch.md) and World::restore() takes it up. It holds what
// the world keeps between ticks that a log can give back; what it leaves out (Box2D's contact
// cache, the radio packets and camera frames in flight, the kickers' charge, the random
// streams' positions) starts afresh, as in a new world.
#pragma once

#include <utility>
#include <vector>

#include "sim/ball.h"
#include "sim/referee.h"
#include "sim/truth.h"
#include "sim/wire/radio_packet.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/time.h"

namespace sim {

struct RobotState {
  RobotTruth truth;           // pose and velocities, world frame
  wire::RadioPacket command;  // what the robot executes, as if received at the state's tick
  bool has_command = false;   // false: no command yet (the watchdog keeps the robot still)
};

struct BallState {
  BallTruth truth;
  BallPhase phase = BallPhase::kStopped;
  double slide_start_speed_mps = 0.0;  // of the current sliding phase (ball.h)
};

struct WorldState {
  wire::Time now;
  BallState ball;
  std::vector<RobotState> robots;  // any order; the world keeps its own (yellow first, by id)
  RefereeState referee;
  // RefBox characters issued and not yet delivered, with the tick each was issued at.
  std::vector<std::pair<wire::Time, wire::RefereeCommand>> referee_in_flight;
};

}  // namespace sim

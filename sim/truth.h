// Ground truth of the world at one tick: what the arena logs and judges, and what the
// referee and (later) the camera renderer see. Never handed to a team (DESIGN.md section 1).
#pragma once

#include <vector>

#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"

namespace sim {

struct BallTruth {
  wire::Vec2 pos_m;
  wire::Vec2 vel_mps;
  bool operator==(const BallTruth&) const = default;
};

struct RobotTruth {
  wire::TeamColour team = wire::TeamColour::kYellow;
  int id = 0;
  wire::Vec2 pos_m;
  double theta_rad = 0.0;  // heading of the kicker, counter-clockwise from +x
  wire::Vec2 vel_mps;
  double omega_radps = 0.0;
  bool operator==(const RobotTruth&) const = default;
};

// A robot in contact with the ball during a tick (a Box2D contact, a kick or the dribbler).
struct BallTouch {
  wire::TeamColour team = wire::TeamColour::kYellow;
  int id = 0;
  bool operator==(const BallTouch&) const = default;
};

struct WorldTruth {
  wire::Time now;
  BallTruth ball;
  std::vector<RobotTruth> robots;  // yellow first, then blue, each by id
  std::vector<BallTouch> touches;  // during the tick that ended at `now`
};

}  // namespace sim

// The world model (paper, section 2.2.2 and Fig. 2): turns tracking's world-frame estimate and
// the RefBox stream into the team-frame Belief that the layers above read, and keeps what needs
// memory across frames (the game state). Which way the team attacks is the TeamFrame passed to
// update(): the team flips it at the second half ('2'), so the belief of the next frame is
// already in the new frame.
//
// Frame change: the team frame is the world frame or the world frame turned by half a turn
// (stp/world/team_frame.h). Positions and velocities are negated by the half turn, headings gain
// pi, angular velocities and every covariance are unchanged (R C R^T = C for R = -I).
#pragma once

#include <optional>

#include "sim/wire/field_geometry.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "stp/tracking/tracked_world.h"
#include "stp/world/belief.h"
#include "stp/world/game_state.h"
#include "stp/world/team_frame.h"

namespace stp::world {

struct WorldModelConfig {
  double robot_radius_m = 0.09;
  double ball_radius_m = 0.0215;
  std::optional<int> goalie_id = 0;
  GameStateConfig game;
  // The match's tick rate (sim physics_hz): set it from the match, it turns ticks into seconds.
  sim::wire::TickRate rate;
};

class WorldModel {
 public:
  WorldModel(sim::wire::TeamColour us, const sim::wire::FieldGeometry& field,
             const WorldModelConfig& config = {});

  void on_referee(sim::wire::RefereeCommand command, sim::wire::Time now);
  // The belief for this frame: `tracked` (world frame) turned into the team frame `frame`.
  const Belief& update(const tracking::TrackedWorld& tracked, const TeamFrame& frame, double dt_s);
  const Belief& belief() const { return belief_; }
  const GameState& game() const { return game_.state(); }

 private:
  sim::wire::FieldGeometry field_;
  WorldModelConfig config_;
  GameStateTracker game_;
  Belief belief_;
};

// Who is closest to the ball (centre distances), from a belief's robots and ball.
BallProximity ball_proximity(const Belief& belief);

}  // namespace stp::world

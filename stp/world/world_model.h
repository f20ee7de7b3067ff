// The world model (paper, section 2.2.2 and Fig. 2): turns tracking's world-frame estimate and
// the RefBox stream into the team-frame Belief that the layers above read, and keeps what needs
// memory across frames (the game state, which way the team attacks after half time).
#pragma once

#include <optional>

#include "sim/wire/field_geometry.h"
#include "sim/wire/referee_command.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"
#include "stp/team_frame.h"
#include "stp/tracking/tracked_world.h"
#include "stp/world/belief.h"
#include "stp/world/game_state.h"

namespace stp::world {

struct WorldModelConfig {
  double robot_radius_m = 0.09;
  double ball_radius_m = 0.0215;
  std::optional<int> goalie_id = 0;
  GameStateConfig game;
};

class WorldModel {
 public:
  WorldModel(sim::wire::TeamColour us, const sim::wire::FieldGeometry& field,
             const WorldModelConfig& config = {});

  void on_referee(sim::wire::RefereeCommand command, sim::wire::Time now);
  // The belief for this frame: `tracked` (world frame) turned into the team frame `frame`.
  const Belief& update(const tracking::TrackedWorld& tracked, const TeamFrame& frame, double dt_s);
  const Belief& belief() const { return belief_; }

 private:
  sim::wire::FieldGeometry field_;
  WorldModelConfig config_;
  GameStateTracker game_;
  Belief belief_;
};

}  // namespace stp::world

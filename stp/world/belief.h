// The belief state of one team at one instant (paper, section 2.2.2): the tracked objects, the
// game state and a few derived facts, all in the team's own frame (DESIGN.md section 5: it
// attacks +x, its goal is at x = -length/2). A plain copyable value with no pointers; every
// layer above tracking (predicates, evaluations, skills, tactics, plays) reads this and nothing
// else of the world. Built once per frame by the WorldModel (world_model.h).
#pragma once

#include <optional>
#include <vector>

#include "sim/wire/field_geometry.h"
#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/tracking/tracked_world.h"
#include "stp/world/game_state.h"

namespace stp::world {

using sim::wire::Vec2;

struct BallView {
  bool valid = false;  // seen at least once: the other fields mean something
  Vec2 pos_m;
  Vec2 vel_mps;
  tracking::Cov2 pos_cov_m2;
  tracking::Cov2 vel_cov_m2ps2;
  bool seen = false;   // in the last incorporated frame
  double age_s = 0.0;  // since last seen
  // Unseen and believed held on this robot's dribbler (tracking's occlusion model).
  std::optional<tracking::RobotRef> on_dribbler_of;
  bool operator==(const BallView&) const = default;
};

struct OwnRobot {
  int id = 0;
  Vec2 pos_m;
  double theta_rad = 0.0;  // kicker heading in the team frame
  Vec2 vel_mps;
  double omega_radps = 0.0;
  double pos_std_m = 0.0;
  bool seen = false;
  double age_s = 0.0;
  bool operator==(const OwnRobot&) const = default;
};

struct Opponent {
  int track_id = 0;
  Vec2 pos_m;
  Vec2 vel_mps;
  double pos_std_m = 0.0;
  bool seen = false;
  double age_s = 0.0;
  bool operator==(const Opponent&) const = default;
};

// Who is near the ball, recomputed every frame (input to possession and to the predicates).
struct BallProximity {
  std::optional<int> closest_own_id;
  double closest_own_m = 1e9;  // centre to ball
  std::optional<int> closest_opponent_track;
  double closest_opponent_m = 1e9;
  bool operator==(const BallProximity&) const = default;
};

struct Belief {
  sim::wire::Time time;
  double dt_s = 1.0 / 30;  // the control period (one camera frame)
  sim::wire::FieldGeometry field;
  double robot_radius_m = 0.09;
  double ball_radius_m = 0.0215;
  std::optional<int> goalie_id;  // our goalie, from the team config
  BallView ball;
  std::vector<OwnRobot> own;        // by id; robots tracking has not lost
  std::vector<Opponent> opponents;  // by track id
  GameState game;
  BallProximity proximity;
  // The match's tick rate, to turn `time` and other Times into seconds (hold times, ages).
  sim::wire::TickRate rate;

  const OwnRobot* robot(int id) const {
    for (const OwnRobot& r : own)
      if (r.id == id) return &r;
    return nullptr;
  }
  const Opponent* opponent(int track_id) const {
    for (const Opponent& o : opponents)
      if (o.track_id == track_id) return &o;
    return nullptr;
  }
  double time_s() const { return rate.seconds(time); }
  double seconds_since(sim::wire::Time t) const { return rate.seconds(time - t); }
  Vec2 our_goal() const { return {-field.half_length(), 0.0}; }
  Vec2 their_goal() const { return {field.half_length(), 0.0}; }
  bool operator==(const Belief&) const = default;
};

}  // namespace stp::world

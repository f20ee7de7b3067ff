// The sensors the skills share, computed once per frame per robot before any skill runs (paper,
// section 4.2: "Commonly used sensors are generated once per frame, ahead of time, to prevent
// unnecessary duplication of effort"): where the ball is relative to the robot's front, whether
// it is on the front or the dribbler, whether the robot can kick and the shot is lined up
// (Table 4's ball_on_front, can_kick, shot_is_good, ball_is_visible, robot_distance_from_wall),
// whether an opponent holds the ball, whether the robot is stuck, and whether the ball is
// pinned at the robot (by a wall or an opponent) so that pushing does not move it.
//
// Predicates that decide transitions both ways carry hysteresis (section 2.2.2: "each boolean
// function incorporates empirically determined hysteresis"): the last frame's sensors are an
// input. A ball believed held on this robot's dribbler (tracking's occlusion model, BallView.
// on_dribbler_of) is on the front and on the dribbler, and not visible.
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "sim/wire/vec2.h"
#include "stp/skills/skill_config.h"
#include "stp/skills/skill_request.h"
#include "stp/world/belief.h"

namespace stp::skills {

struct BallSensors {
  bool ball_valid = false;  // the ball has been seen: the ball fields mean something
  Vec2 ball_m;
  Vec2 ball_vel_mps;
  double ball_speed_mps = 0.0;
  Vec2 ball_local_m;              // in the robot's frame (x through the kicker)
  double ball_dist_m = 1e9;       // centre to ball centre
  double ball_front_gap_m = 1e9;  // ball surface to the front plane, along the heading
  bool ball_is_visible = false;   // seen lately and not hidden on our dribbler
  bool ball_held = false;         // tracking believes it on our dribbler
  bool ball_lost = false;         // neither visible nor held for ball_lost_s
  bool ball_on_front = false;     // touching the front (with hysteresis)
  bool ball_on_dribbler = false;  // within the dribbler's grip
  bool kicker_ready = false;      // recharged since the last kick we saw
  bool kicking_allowed = false;   // the game state lets us kick
  bool can_kick = false;          // on the front, ready, allowed
  // Where the ball should go (aim_target()), the kick's direction error toward it, and whether
  // that error is inside the shot tolerance (shot_tolerance()).
  std::optional<Vec2> aim_target_m;
  double aim_error_rad = 0.0;
  bool shot_is_good = false;
  double robot_distance_from_wall_m = 0.0;
  double ball_distance_from_wall_m = 0.0;
  std::optional<int> opponent_on_ball;  // track id of an opponent holding the ball
  double opponent_ball_gap_m = 1e9;     // nearest opponent's surface to the ball's surface
  // The ball has stayed within ball_still_m of ball_still_ref_m since ball_still_since, for
  // ball_still_s (what the referee's stuck rule times, seen by the team).
  Vec2 ball_still_ref_m;
  std::optional<sim::wire::Time> ball_still_since;
  double ball_still_s = 0.0;
  bool ball_at_wall = false;  // the ball's surface within pinned_wall_gap_m of a wall
  // The ball at this robot (on the front, or its surface within spin_near_ball_m), held from
  // the other side by a wall or an opponent on it, or with an opponent within pinned_crowd_m
  // (the referee's "between robots"), and still for pinned_s: pushing does not move it (a ball
  // stuck at the wall, a scrum).
  bool ball_pinned = false;
  std::optional<sim::wire::Time> slow_since;  // the robot has not moved since
  bool robot_stuck = false;                   // ... for stuck_s
  bool operator==(const BallSensors&) const = default;
};

// Where the ball should go for this machine: MoveBall and DribbleToPoint the tactic's target;
// Receive the deflection target if any; Goalie a clear along the line from our goal through
// the ball; the other machines none.
std::optional<Vec2> aim_target(Machine machine, const SkillParams& params,
                               const world::Belief& belief, const SkillConfig& config);
// The aim error a shot may have: the tactic's tolerance; at least clear_tolerance_rad for
// KickAnywhere and the goalie.
double shot_tolerance(Machine machine, const SkillParams& params, const SkillConfig& config);

// The sensors of `robot` this frame. `previous`: the same robot's sensors of the last frame (for
// hysteresis), null on the first. `last_kick`: when the robot was last seen to kick.
BallSensors compute_ball_sensors(const world::Belief& belief, const world::OwnRobot& robot,
                                 Machine machine, const SkillParams& params,
                                 const SkillConfig& config, const BallSensors* previous,
                                 std::optional<sim::wire::Time> last_kick);

}  // namespace stp::skills

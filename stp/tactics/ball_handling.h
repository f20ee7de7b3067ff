// What the active tactics of Table 2 (the ones that handle the ball, paper section 3.2) share:
//  - when the rules let a robot touch the ball (SSL 2004 laws and the 2003-04 RefBox): not
//    after a stop ('S'), not while a kickoff or penalty is set up (ours until the ready signal),
//    not before the opponent's restart is taken; our free kick may be taken at once, because the
//    RefBox sent no ready signal for free kicks (sim/referee.h: "a free kick command issued,
//    waiting for the ball to be kicked");
//  - the request that waits for the ball meanwhile: behind the ball on the line from the aim,
//    outside the 500 mm circle, facing the ball (the placement rules of position.h);
//  - the approach point behind the ball that MoveBall's GotoBall lines up from, for estimates;
//  - whether the ball is at a robot (on its front, slow relative to it, or on its dribbler);
//  - a watcher that sees a kick leave the robot toward its target, the success of shoot, pass,
//    clear, active_def and charge_ball (section 5.3: the active tactic's success steps the play);
//  - the run() of the tactics that move the ball without a kick (dribble_to_position,
//    dribble_to_region, spin_to_region, steal) up to their success tests: each keeps only its
//    target and what "done" means;
//  - the kick of our restart (restart_kick): the kicker touches the ball once, with the kick
//    (SSL laws: no second touch), so it can neither pull the ball off a wall nor dribble it
//    clear first; the ball can go only where the kicker can stand behind it. Where the wanted
//    direction is shut (a ball the referee placed 0.1 m from a wall, in a corner, beside a
//    defense area, a robot behind it), the kick goes the open direction whose course, a bank
//    off the nearest wall included, is nearest the wanted one.
#pragma once

#include <optional>
#include <vector>

#include "sim/wire/vec2.h"
#include "stp/eval/shapes.h"
#include "stp/skills/skill_request.h"
#include "stp/tactics/position.h"
#include "stp/tactics/tactic.h"
#include "stp/world/belief.h"

namespace stp::tactics {

// Our restart's kick (restart_kick below).
struct RestartKickConfig {
  // GotoBall's staging point behind the ball (skill_config.h: touch 0.0965 m plus approach_gap
  // 0.1 m): the skills line up there, so it must be reachable too.
  double stage_m = 0.2;
  double search_step_rad = 0.05;    // kick directions are tried this far apart (126 on a circle)
  double bank_m = 0.6;              // a kick meeting a wall within this is judged by its rebound
  double robot_clearance_m = 0.02;  // the approach keeps the kicker's body this far from others
  // Added to the wall margin where the kicker stands and lines up: the skills judge the same
  // points from a ball estimate a few millimetres off (GotoBall faces the wall, to pull the ball
  // off it, when its staging point is within 0.11 m of a wall; ball_approach.h).
  double noise_margin_m = 0.005;
  // With no pass open after this long from the restart command, the kicker kicks anyway (a
  // strong SSL team takes a free kick within a few seconds; the referee forces play on at 10 s).
  double wait_s = 2.0;
  double min_kick_mps = 2.0;  // a kick that is no pass leaves at least this fast
  double here_rad = 0.35;     // a kicker facing the ball within this lines up its own kick
  // A turned kick whose ball (its rebound included) runs through our defense area within this
  // is never taken: it would cross the front of our own goal (an own goal, a foul).
  double own_area_check_m = 1.5;
  bool operator==(const RestartKickConfig&) const = default;
};

struct BallHandlingConfig {
  // Robot centre behind the ball's centre where the approach lines up: the front (0.075 m)
  // and the ball (0.0215 m) touch at 0.0965 m, plus about 5 cm to turn in.
  double approach_m = 0.15;
  // The ball is at the robot: centres within this (0.0965 m on the plate, plus tracking noise
  // and the dribbler's give) and relative speed below at_ball_rel_speed_mps.
  double at_ball_m = 0.12;
  double at_ball_rel_speed_mps = 0.5;
  double max_kick_mps = 4.0;  // the kicker (paper, section 2.2.4: 3.5 to 4 m/s)
  // Aim tolerance for the Kick skill: the open interval's half-width less this margin (the
  // kicker's own spread), never below min_aim_tolerance_rad.
  double aim_margin_rad = 0.02;
  double min_aim_tolerance_rad = 0.01;
  PlacementRules placement;
  RestartKickConfig restart;
  bool operator==(const BallHandlingConfig&) const = default;
};

// The laws let our ball-handling tactics touch the ball now (see the header comment). While
// halted every robot is stopped by the team, so the tactics plan as in play.
bool may_touch_ball(const world::GameState& game);

// The direction of v (0 for a zero vector).
double heading_of(Vec2 v);

// The point `back_m` behind the ball on the line from `aim` through the ball (behind toward our
// goal when the aim is the ball itself).
Vec2 behind_ball(Vec2 ball, Vec2 aim, double back_m);

// The Kick skill's tolerance for an open interval of `width_rad`.
double aim_tolerance(double width_rad, const BallHandlingConfig& config);

// A Position request behind the ball (on the line from `aim`), outside the 500 mm circle and
// facing the ball, with the keep-out circle and ball avoidance for the navigator: what a
// ball-handling tactic does while the laws keep it off the ball.
skills::SkillRequest wait_off_ball(const world::Belief& belief, Vec2 aim,
                                   const BallHandlingConfig& config);

// The ball is at `robot`: on its dribbler (tracking's occlusion model), or its centre within
// config.at_ball_m of the robot's and slower than config.at_ball_rel_speed_mps relative to it.
bool ball_at_robot(const world::Belief& belief, const world::OwnRobot& robot,
                   const BallHandlingConfig& config);

// Every robot but `own_id` (and `other_own_id`, a pass receiver) as discs grown by the ball's
// radius: the obstacles of a kick from the ball (tactic_geometry.h's robot_circles).
std::vector<eval::Circle> kick_obstacles(const world::Belief& belief, int own_id,
                                         std::optional<int> other_own_id = std::nullopt);

// Time for robot `robot_id` to reach the approach point for kicking the ball toward `aim`.
double time_to_approach(const world::Belief& belief, int robot_id, Vec2 aim,
                        const BallHandlingConfig& config);

// The restart is ours to take now, or the game runs: a positioning tactic's work is done once
// its robot is in place (the play steps on to the kick).
bool restart_ready(const world::GameState& game);

// A kicker's pose at a restart: `back_m` behind the ball on the line from `aim`, facing `aim`.
// Legal for the kicker: inside the walls and out of both defense areas, but at the ball (the
// 400 mm penalty line and the kickoff half-line of position.h are for the others). While the
// 500 mm rule is in force (a stop, their restart) position.h's full rules apply instead.
struct KickerPose {
  Vec2 pos_m;
  double theta_rad = 0.0;
};
KickerPose kicker_pose(const world::Belief& belief, Vec2 ball, Vec2 aim, double back_m,
                       const PlacementRules& rules);

// The Position request to a kicker pose: around the ball without touching it (avoid_ball; the
// navigator's ball disc, grown by the robot's radius, is 0.11 m plus the skill's margin, inside
// the 0.15 m a kicker stands back), the keep-out circle when it applies.
skills::SkillRequest kicker_request(const world::Belief& belief, const KickerPose& pose,
                                    const PlacementRules& rules);

// The robot is within `tolerance_m` and `tolerance_rad` of the pose.
bool at_pose(const world::OwnRobot& robot, const KickerPose& pose, double tolerance_m,
             double tolerance_rad);

// Our restart is pending (set up or ready): the kicker's one touch is the kick.
bool our_restart(const world::GameState& game);

// Where a ball kicked from `ball` along `dir` (unit) goes: along `dir`, or its mirror image
// when it meets a side or end wall (not a goal mouth) within config.bank_m.
Vec2 kick_course(const world::Belief& belief, Vec2 ball, Vec2 dir, const RestartKickConfig& config);

// Robot `robot_id` can kick the ball along `dir` (unit) with one touch: its centre at the
// touch point (front on the ball), `back_m` behind it (its pose) and at config.stage_m behind
// is inside the walls (the pose and staging point with the placement's wall margin), out of
// both defense areas (the robot's body; the pose with the defense margin), and clear of every
// other robot (unless `robots` is false). The pose and staging point keep
// restart.noise_margin_m more from the walls.
bool kick_approach_clear(const world::Belief& belief, int robot_id, Vec2 ball, Vec2 dir,
                         double back_m, const BallHandlingConfig& config, bool robots = true);

// A ball kicked from `ball` along `dir` (unit) runs through our defense area within
// `length_m`, its rebound (kick_course) included: across the front of our own goal.
bool crosses_our_defense_area(const world::Belief& belief, Vec2 ball, Vec2 dir,
                              const RestartKickConfig& config, double length_m);

// The restart's kick: `dir` (unit, from the ball) open to the kicker, its course, and how far
// (radians) the course is from the wanted direction.
struct RestartKick {
  Vec2 dir;
  Vec2 course;
  double off_rad = 0.0;
};

// The kick nearest to `want` (unit, from the ball): `want` itself when it is open
// (kick_approach_clear), else the open direction whose course is nearest `want` (ties: the
// direction nearer `want`, then the first tried, counter-clockwise first); never one whose
// course runs through our defense area (restart.own_area_check_m). When robots shut
// every direction, the same search without them (they move; the kicker waits at that pose).
// nullopt when the walls and defense areas leave no direction open.
std::optional<RestartKick> restart_kick(const world::Belief& belief, int robot_id, Vec2 ball,
                                        Vec2 want, double back_m, const BallHandlingConfig& config);

struct KickWatchConfig {
  double near_m = 0.15;            // robot centre to ball centre: the robot is at the ball
  double min_speed_mps = 1.0;      // a ball leaving faster than this was kicked
  double heading_slack_rad = 0.1;  // beyond the tolerance given, for the ball's own spread
  double memory_s = 0.5;           // a kick must follow being at the ball within this time
  bool operator==(const KickWatchConfig&) const = default;
};

// Sees the ball leave the robot: the robot was at the ball within the last memory_s, and now
// the ball moves away from it faster than min_speed_mps with its velocity within
// tolerance + slack of the direction to the target. Once seen it stays seen (the tactic keeps
// reporting success until the play steps on). Counts frames (one update per run), so no clock.
class KickWatch {
 public:
  explicit KickWatch(KickWatchConfig config = {}) : config_(config) {}
  // Call once per frame from run(); returns kicked().
  bool update(const world::Belief& belief, const world::OwnRobot& robot, Vec2 target_m,
              double tolerance_rad);
  bool kicked() const { return kicked_; }
  bool was_near() const { return frames_since_near_.has_value(); }

 private:
  KickWatchConfig config_;
  std::optional<int> frames_since_near_;
  bool kicked_ = false;
};

// How a tactic that moves the ball without a kick asks the skills for it.
struct CarryRequest {
  skills::Machine machine = skills::Machine::kDribbleToPoint;  // or MoveBall (spin, steal)
  skills::TacticKind tactic = skills::TacticKind::kDribble;    // what the skills condition on
  double theta_rad = 0.0;  // the robot's heading at the end (DribbleToPoint)
  // How the log shows it (Fig. 5): false, `to` is where the robot takes the ball (debug target);
  // true, `to` is where the ball is sent while the robot goes to the ball (debug aim, and the
  // ball as the debug target).
  bool to_is_aim = false;
  const char* note = "";  // the debug note while it carries
};

struct Carry {
  TacticOutput output;
  // The robot, when the carry runs and the tactic's success test applies; nullptr when `output`
  // is already the whole answer (no robot or no ball, or waiting during a stoppage).
  const world::OwnRobot* robot = nullptr;
};

// The shared body of those tactics' run(), in order:
//  - without the robot or the ball: no request (Stop), note "no ball";
//  - while the laws keep robots off the ball (may_touch_ball): wait_off_ball behind the ball on
//    the line from `to`, note "wait for restart";
//  - else the carry: `carry.machine` with the ball to `to`, no kick, `carry.tactic`,
//    `carry.theta_rad`, both defense areas avoided.
// `to` is the tactic's target for this frame (it may be computed before the ball is known to be
// valid: without a ball it is not used).
Carry carry_ball(const world::Belief& belief, int robot_id, Vec2 to, const CarryRequest& carry,
                 const BallHandlingConfig& config);

}  // namespace stp::tactics

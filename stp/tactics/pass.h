// The `pass <role>` tactic (paper, Table 2, active; section 4.1: "The shooting and passing
// tactics are good examples. The skills executed by the two are very similar, but the resulting
// behavior can be quite different due to the different parameter assignments"): the MoveBall
// machine, as shoot, but aimed at the teammate holding the role and kicked only as hard as the
// pass needs.
//  - target: eval::aim from the ball through a reception segment at the receiver (a robot
//    width, across the pass; eval::reception_segment) past every other robot, with the aim's
//    hysteresis toward last frame's point;
//  - kick speed: the ball should reach the receiver's front at arrival_speed_mps (1.25 m/s, slow
//    enough to trap on the dribbler, fast enough not to be cut out), by the two-phase ball model
//    (DESIGN.md section 7: it slides at 3.6 m/s^2 until 5/7 of its speed, then rolls at
//    0.35 m/s^2), capped by the kicker's 4 m/s;
//  - a blocked lane: keep the ball (DribbleToPoint where it lies, facing the receiver) until a
//    lane opens (the receiver's position_for_pass keeps moving to open one);
//  - a receiver still on its way (faster than ready_speed_mps): keep the ball the same way
//    until it settles (a pass at a moving robot goes where it was, and receive_pass holds where
//    it is when the pass comes), for at most max_wait_s of open lane: then pass anyway, the
//    receiver meets the ball on its line. Once the kick is decided it is kept while the lane
//    stays open;
//  - no receiver bound to the role: wait behind the ball facing it;
//  - our restart (a free kick; the kicker touches the ball once, with the kick, so it never
//    dribbles): the pass when its lane is open and the kicker can kick along it
//    (ball_handling.h's kick_approach_clear); without one, it waits at the pose of the open kick
//    nearest the receiver, and after restart.wait_s from the restart command it kicks: at the
//    goal when a shot is open along a kickable line, else along the line it already stands on
//    (position_for_kick's choice) when that kick is open, else the open kick nearest the
//    receiver (often a bank off the wall, ball_handling.h's restart_kick), at least
//    restart.min_kick_mps; either is kept once chosen (no oscillation between kicks; the receiver
//    holds still for the pass);
//  - succeeded once the ball leaves the robot toward the receiver (ball_handling.h's KickWatch),
//    for a restart kick that is no pass in any direction.
// Failed when an opponent takes the ball (possession_loss.h).
#pragma once

#include <optional>
#include <string_view>

#include "stp/eval/aim.h"
#include "stp/tactics/ball_handling.h"
#include "stp/tactics/possession_loss.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

// The two-phase ball model (DESIGN.md section 7; sim/ball.h simulates the same).
struct BallModel {
  double slide_decel_mps2 = 3.6;
  double roll_decel_mps2 = 0.35;
  double roll_ratio = 5.0 / 7.0;  // rolling starts at this fraction of the kick speed
  bool operator==(const BallModel&) const = default;
};

// The speed of a ball kicked at `kick_mps` after it has travelled `distance_m`; 0 when it stops
// before.
double ball_speed_after(double kick_mps, double distance_m, const BallModel& model = {});

// How far a ball moving at `speed_mps` now travels in `t_s` (then it lies still). A ball of
// unknown history is taken to slide only while it is faster than the roll speed of the
// fastest kick (roll_ratio * max_kick_mps: nothing slower can still be sliding after a full
// kick) and to roll below it: a slowly sliding ball is then predicted a little too far.
double ball_travel_m(double speed_mps, double t_s, double max_kick_mps,
                     const BallModel& model = {});

// The kick speed that makes the ball arrive at `arrival_mps` after `distance_m`, capped at
// `max_kick_mps`. The inverse of ball_speed_after: with the arrival in the rolling phase
// v0^2 = (va^2 + 2 a_r d) / (k^2 + (1 - k^2) a_r / a_s) (k the roll ratio), else (still
// sliding) v0^2 = va^2 + 2 a_s d.
double kick_speed_for_arrival(double distance_m, double arrival_mps, double max_kick_mps,
                              const BallModel& model = {});

struct PassConfig {
  double arrival_speed_mps = 1.25;
  // A receiver slower than this stands where the pass is aimed (tracking noise on a robot
  // standing still is a few cm/s; one still braking is faster).
  double ready_speed_mps = 0.3;
  // The longest the passer keeps an open lane waiting for the receiver to settle: a second
  // lets a defender close the lane.
  double max_wait_s = 0.6;
  BallModel ball;
  BallHandlingConfig handling;
  eval::AimConfig aim;
  KickWatchConfig kick_watch;
  bool operator==(const PassConfig&) const = default;
};

class Pass : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit Pass(RoleRef receiver, PassConfig config = {});
  std::string_view name() const override { return "pass"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  // run() without the possession-loss failure (possession_loss.h).
  TacticOutput decide(const TacticContext& ctx);
  enum class RestartMode { kUndecided, kPass, kKick };
  std::optional<eval::AimResult> pass_aim(const world::Belief& b, const world::OwnRobot& me,
                                          const world::OwnRobot& receiver) const;
  double pass_speed(const world::Belief& b, Vec2 target) const;
  // The MoveBall request that kicks at `target` (the pass's parameters).
  void kick_request(Vec2 target, double speed_mps, double tolerance_rad, TacticOutput& out) const;
  // The direction from the robot through the ball when it stands and faces there (within
  // restart.stage_m + 0.05 m and restart.here_rad) and that kick is open and misses our defense
  // area.
  std::optional<Vec2> kick_from_here(const world::Belief& b, const world::OwnRobot& me) const;
  TacticOutput run_restart(const TacticContext& ctx, const world::OwnRobot& me,
                           const world::OwnRobot* receiver);

  RoleRef receiver_;
  PassConfig config_;
  RestartMode restart_mode_ = RestartMode::kUndecided;
  Vec2 restart_target_m_;  // the committed restart kick (kKick)
  double restart_speed_mps_ = 0.0;
  double restart_tolerance_rad_ = 0.0;
  const char* restart_note_ = "";
  std::optional<sim::wire::Time> lane_open_since_;  // the lane open, the pass not yet decided
  bool committed_ = false;                          // the kick is decided (the receiver ready)
  std::optional<Vec2> last_aim_;                    // for the aim's hysteresis
  double last_tolerance_rad_ = 0.0;                 // of last_aim_, for the kick watch
  KickWatch watch_;
  PossessionLoss loss_;
};

}  // namespace stp::tactics

// The `active_def [(coordinate)]` tactic (paper, Table 2, active): the defender that goes for
// the ball. Three things a strong SSL defender does, chosen each frame with hysteresis
// (section 4.1: the choice must not flicker between actions that each take seconds):
//
//  - intercept: the ball moves (faster than move_enter_mps, until it slows under
//    move_leave_mps) and is not yet at the robot: meet it at the first point of its path the
//    robot can reach before it (intercept_point: the two-phase ball model of pass.h along the
//    ball's velocity, up to the walls, never in a defense area), standing on the path facing the
//    ball (a ball rolling at our goal is met on its line, as far up it as the robot can get);
//  - contest: an opponent has the ball (closest to it within holder_enter_m and clearly closer
//    than us, until it is farther than holder_leave_m or we are closer): first stand between
//    the ball and our goal (guard_point: guard_m from the ball on the line to our goal's
//    centre), facing the ball; once there (goal-side: within goal_side_enter_m of that line and
//    behind the ball, until goal_side_leave_m), or from anywhere within challenge_m of the ball,
//    close in with the MoveBall machine, whose GotoBall steals the ball (Table 11's CanSteal ->
//    StealBall) and which clears it when it comes free;
//  - clear: otherwise the MoveBall machine with TacticKind::kClear and KickMode::kKickIfWeCan:
//    it kicks when the kick toward the target is lined up and pushes the ball that way otherwise.
//
// The target of the clearing kick is the coordinate when the play gives one, else the clearing
// aim of clear.h (the widest open way to their goal line). The Kick skill's tolerance is the
// open interval's half-width (less a margin), or coordinate_tolerance_rad toward a coordinate.
// Succeeded once the ball leaves the robot fast toward the target. Waits off the ball during
// stoppages. It never fails on the opponent's possession: contesting it is its job.
//
//            our goal ][ . . . . guard . . . (ball) <-o opponent
//                              ^ the robot, facing the ball, guard_m from it
#pragma once

#include <optional>
#include <string_view>

#include "stp/tactics/ball_handling.h"
#include "stp/tactics/clear.h"
#include "stp/tactics/pass.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"

namespace stp::tactics {

struct ActiveDefConfig {
  // Kick toward a coordinate when aimed within this (about 17 degrees: getting the ball away
  // matters more than where exactly it goes).
  double coordinate_tolerance_rad = 0.3;
  // A ball faster than this is intercepted, until it is slower than move_leave_mps (a rolling
  // ball slower than that is met by GotoBall's own look-ahead).
  double move_enter_mps = 0.8;
  double move_leave_mps = 0.4;
  // Ball this near the robot's centre: no interception, MoveBall takes it (its GotoBall meets a
  // moving ball within 0.6 s, skill_config.h).
  double near_ball_m = 0.35;
  double intercept_step_s = 0.05;    // the path is searched this finely (1.5 frames at 30 Hz)
  double intercept_horizon_s = 2.5;  // ... this far ahead (a pass across the field)
  // The robot must be there this much before the ball: the latency (about 0.1 s) and the turn.
  double intercept_margin_s = 0.15;
  // The holder: an opponent within holder_enter_m of the ball and at least holder_lead_m
  // closer than our nearest robot; it stays the holder until farther than holder_leave_m or no
  // longer closer than us.
  double holder_enter_m = 0.2;
  double holder_leave_m = 0.3;
  double holder_lead_m = 0.05;
  // Centre to ball when guarding: a robot's radius, the ball's, and a robot's width to react
  // in (the holder cannot dribble around it without the defender moving across).
  double guard_m = 0.3;
  // Goal-side: within this of the ball-to-goal line, and behind the ball (toward our goal).
  double goal_side_enter_m = 0.12;
  double goal_side_leave_m = 0.3;
  // Within this of the ball (centre to ball) the holder is challenged from wherever the robot
  // is: GotoBall's steal_engage_m (0.45 m, skill_config.h) and a little; a challenge goes on
  // out to challenge_m + challenge_slack_m.
  double challenge_m = 0.5;
  double challenge_slack_m = 0.15;
  BallModel ball;
  ClearConfig clear;  // the default target, the handling numbers and the kick watch
  bool operator==(const ActiveDefConfig&) const = default;
};

// Where robot `robot_id` meets the moving ball first: the ball's point on its path (ball) and
// where the robot's centre stands to take it on its front (robot, on the path beyond the ball),
// with the time the ball gets there. nullopt when the ball is still, or the robot cannot reach
// any point of its path in time before it stops or reaches a wall.
struct Intercept {
  Vec2 ball_m;
  Vec2 robot_m;
  double t_s = 0.0;
};
std::optional<Intercept> intercept_point(const world::Belief& belief, int robot_id,
                                         const ActiveDefConfig& config);

// The point guard_m from the ball on the line to our goal's centre (made legal for a field
// player: out of our defense area).
Vec2 guard_point(const world::Belief& belief, const ActiveDefConfig& config);

class ActiveDef : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  explicit ActiveDef(std::optional<Coordinate> target, ActiveDefConfig config = {});
  std::string_view name() const override { return "active_def"; }
  bool active() const override { return true; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

  enum class Mode { kClear, kIntercept, kGuard, kChallenge };
  Mode mode() const { return mode_; }

 private:
  // The clearing target and its kick tolerance, with the aim's hysteresis.
  Vec2 clear_target(const world::Belief& b, const world::OwnRobot& me, double& tolerance);
  // The opponent with the ball (hysteresis on holder_), if any.
  std::optional<int> update_holder(const world::Belief& b);
  bool goal_side(const world::Belief& b, const world::OwnRobot& me, bool was) const;
  void move_ball(Vec2 to, double tolerance, TacticOutput& out) const;

  std::optional<Coordinate> target_;
  ActiveDefConfig config_;
  std::optional<Vec2> last_aim_;  // the clearing aim's hysteresis (no coordinate given)
  std::optional<int> holder_;     // the opponent track holding the ball
  bool moving_ = false;           // the ball's speed, with hysteresis
  Mode mode_ = Mode::kClear;
  KickWatch watch_;
};

}  // namespace stp::tactics

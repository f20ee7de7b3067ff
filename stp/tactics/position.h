// The `position <coordinate> <theta>` tactic (paper, Table 2, non-active): go to a point and
// hold a heading. Position is what every non-active tactic finally asks of its robot, so this
// file also holds the placement rules they all obey when they pick where to stand, and the
// request that carries them to the skill layer (Position machine, section 3.2):
//  - only the goalie may stand in our defense area, and nobody in theirs (SSL 2004, as
//    SkillParams' defaults say); a target inside one is moved to its nearest edge, grown by the
//    robot's radius so that the whole robot is out;
//  - during a stop ('S') and while a restart for them is pending, the whole robot keeps 500 mm
//    from the ball (the laws' stop distance; the request's ball_keep_out_m says the same to the
//    navigator);
//  - kickoff: our half only; penalty: 400 mm behind the ball and a margin (the laws of 2004;
//    the goalie of the defending side stays on its goal line instead), each from the stop
//    before the restart when the team knows it comes (world::GameState::prepares);
//  - on the field, clear of the walls.
// A target that breaks a rule goes to the nearest point that keeps them all. The tactics also
// share here the robots their evaluations reason about (other_robots) and the sampled
// positions of position_for_* (RegionSampler; section 4.3, "Target Position Evaluation").
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "stp/eval/sample_target.h"
#include "stp/eval/shapes.h"
#include "stp/skills/skill_request.h"
#include "stp/tactics/tactic.h"
#include "stp/tactics/tactic_declaration.h"
#include "stp/tactics/tactic_params.h"
#include "stp/world/belief.h"

namespace stp::tactics {

struct PlacementRules {
  double stop_keep_out_m = 0.5;   // ball to robot edge during a stop (SSL laws)
  double penalty_behind_m = 0.4;  // behind the ball at a penalty (SSL 2004 laws)
  // ... and this more: the referee judges the true centre against the mark, and a robot
  // settles a few centimetres off its target (tracking, a push) and must still count.
  double penalty_margin_m = 0.05;
  double defense_margin_m = 0.06;   // beyond the robot's radius (the navigator keeps 0.05)
  double wall_margin_m = 0.02;      // between the robot's edge and a wall
  double keep_out_margin_m = 0.02;  // beyond the keep-out circle, against tracking noise
  bool operator==(const PlacementRules&) const = default;
};

enum class Placement { kFieldPlayer, kGoalie };

// The 500 mm rule is in force: a stop, or a restart for them not yet taken. The goalie is
// exempt at their penalty and in the stop before it (it must stay on its line, whatever the
// ball's distance).
bool ball_keep_out_applies(const world::Belief& belief, Placement who);

// `p` when it keeps every rule; otherwise the nearest point found that does.
Vec2 legal_position(const world::Belief& belief, Vec2 p, Placement who,
                    const PlacementRules& rules = {});
bool is_legal_position(const world::Belief& belief, Vec2 p, Placement who,
                       const PlacementRules& rules = {});

// The ball for the defensive evaluations: the tracked ball, or a still ball at the field's
// centre before the ball was ever seen (defenders then take their neutral places).
eval::BallState ball_state(const world::Belief& belief);

// The robots an evaluation from this robot's point of view reasons about (section 4.3: "a
// list of specified obstacles"): every robot but itself, grown by the ball's radius so that a
// ball's edge clears them, leaving out any robot the ball is touching (a kicker or a dribbler:
// the ball is already past its body, and from inside an obstacle nothing looks open).
std::vector<eval::Circle> other_robots(const world::Belief& belief, int robot_id);

// The direction from `from` to the ball (0 when they coincide).
double heading_to_ball(const world::Belief& belief, Vec2 from);

// A Position request to `target_m` (already legal) facing the ball, or holding `theta_rad`
// when it is given, with the navigation flags of the rules (defense areas, keep-out).
skills::SkillRequest position_request(const world::Belief& belief, Vec2 target_m,
                                      std::optional<double> theta_rad, Placement who,
                                      const PlacementRules& rules = {});

// Inside the region, or within `tolerance_m` of it.
bool region_contains(const eval::Region& region, Vec2 p, double tolerance_m = 0.0);

// The sample-based target of a position_for_* tactic (section 4.3): samples from the region,
// each valued where the robot would really stand (its legal position), and the previous sample
// kept while it is alpha-near-optimal and still in the region (a ball-relative region moves).
class RegionSampler {
 public:
  struct Choice {
    Vec2 target_m;  // legal
    double value = 0.0;
    bool kept_previous = false;
  };

  // Draws from `rng` only (the team's decision stream), and remembers the choice.
  Choice choose(const world::Belief& belief, const eval::Region& region,
                const eval::Objective& objective, const eval::SampleConfig& config,
                sim::wire::RandomStream& rng, const PlacementRules& rules);
  // The target an estimate uses, without drawing: the previous choice while it is in the
  // region, else the region's centre; legal.
  Vec2 estimate_target(const world::Belief& belief, const Region& region,
                       const PlacementRules& rules) const;
  std::optional<Vec2> previous() const { return previous_; }

 private:
  std::optional<Vec2> previous_;  // the raw sample (in the region), before legal_position
};

class Position : public Tactic {
 public:
  // The play language's signature and the factory (tactic_declaration.h).
  static TacticDeclaration declaration();
  Position(Coordinate c, double theta_rad, PlacementRules rules = {});
  std::string_view name() const override { return "position"; }
  bool active() const override { return false; }
  TacticOutput run(const TacticContext& ctx) override;
  double estimated_time_s(const TacticContext& ctx) const override;

 private:
  Vec2 target(const world::Belief& belief) const;

  Coordinate c_;
  double theta_rad_;
  PlacementRules rules_;
};

}  // namespace stp::tactics

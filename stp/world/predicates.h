// The play language's state predicates (paper, section 2.2.2, section 5.2.1 and Table 6):
// boolean functions of the belief and the game state, each with hysteresis so that it does not
// flicker at its decision boundary. Updated once per frame; plays ask for values by
// PredicateCall (predicate_registry.h has the names).
//
//   possession  our_ball, their_ball, loose_ball: the PossessionTracker's owner (possession.h:
//               distance hysteresis and a hold time).
//   position    ball_their_side (x > 0), ball_our_side (x < 0), ball_midfield (|x| < a sixth of
//               the length: the middle third), ball_in_their_corner / ball_in_our_corner (beside
//               the defense area: |y| > half its width and |x| beyond a line a robot radius in
//               front of it, where a shooter sees the goal past the goalie at a poor angle),
//               ball_x_gt X, ball_x_lt X, ball_absy_gt Y, ball_absy_lt Y. Each comparison has a
//               dead band of band_m either side of its threshold: true once the ball is band_m
//               past it, false once it is band_m back on the other side, unchanged in between.
//               A first value (or the first after the ball was lost) is the plain comparison.
//               An unknown ball (never seen) makes all of them false.
//   opponents   nopponents_our_side N: at least N opponents in our half, each opponent with the
//               same dead band around the half-way line (remembered per track).
//   restarts    our_ / their_ kickoff, freekick (direct or indirect), penalty: from the call
//               of the restart (k K f F i I p P) until it ends (the kick, a force start, or a
//               stop); plain game state, which does not flicker. A kickoff or penalty is true
//               already during the stop before its call when the team knows it comes
//               (GameState::expected: after a goal, at a half's start, the ball on a penalty
//               mark), so that the robots walk to their places during the stop.
//   offense, defense: see below.
//
// offense and defense ("a fairly complex combination of the present and past possession of
// the ball and its present and past position on the field", section 5.2.1). While a restart is
// pending or expected both are false: restart plays are chosen by the restart predicates, and an
// open-play offense play must not take our kickoff. Otherwise exactly one is true, offense when:
//   1. we have the ball; defense when they have it; else (a loose ball)
//   2. the side that had the ball last, if within memory_s (a pass or a shot in flight, a
//      rebound, a tackle that knocked the ball free); the taker of a restart counts as having
//      had it when the restart ended;
//   3. else where the ball is: offense in their half, defense in ours (the hysteretic
//      ball_their_side / ball_our_side); unchanged on the line itself.
// The answer changes only after the rule has given the other answer for hold_s, except at the
// end of a restart, which decides at once. While the game is halted or stopped (no ball in
// play, the referee places it) the answer is kept.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/wire/time.h"
#include "stp/world/belief.h"
#include "stp/world/possession.h"
#include "stp/world/predicate_registry.h"

namespace stp::world {

struct PredicatesConfig {
  PossessionConfig possession;
  // Dead band either side of every position threshold: several times the ball's tracking noise
  // (a few millimetres), about a ball diameter, so a ball resting on a line or rolling along it
  // does not toggle the answer, yet a ball that really crosses is seen within 5 cm.
  double band_m = 0.05;
  // The middle third of the field is midfield.
  double midfield_fraction = 1.0 / 3;
  // A loose ball still belongs to the side that had it this recently: long enough for a pass
  // across the field (2 m at 3.5 m/s is 0.6 s), short enough that a ball left alone is judged
  // by where it lies.
  double memory_s = 1.0;
  // offense/defense change only after the rule has said so this long (six frames at 30 Hz): a
  // contested ball changing hands every few frames does not make the team switch plays.
  double hold_s = 0.2;
  bool operator==(const PredicatesConfig&) const = default;
};

struct PredicateValue {
  std::string name;  // describe(call)
  bool value = false;
  bool operator==(const PredicateValue&) const = default;
};

class Predicates {
 public:
  explicit Predicates(const PredicatesConfig& config = {});

  // Once per frame, with the frame's belief (its proximity filled in by the WorldModel).
  void update(const Belief& belief);
  // Registers a parameterised call: starts its own hysteresis state, keyed by (id, arg), from
  // the last update, and every later update() keeps it current. The team registers every call
  // of its playbook when it loads it, so that reading a predicate never changes the world model.
  // A parameterless predicate needs no registration; registering one twice changes nothing.
  void watch(const PredicateCall& call);
  // The value for the last update. A parameterised call that was never registered has no
  // hysteresis: it answers the plain comparison.
  bool value(const PredicateCall& call) const;
  bool value(PredicateId id) const { return value(PredicateCall{id, 0}); }

  const PossessionState& possession() const { return possession_.state(); }
  // For the log: every parameterless predicate in Table 6 order, then every registered
  // parameterised call in (id, arg) order.
  std::vector<PredicateValue> values() const;

 private:
  using Key = std::pair<PredicateId, double>;

  bool fixed_value(PredicateId id) const;  // a parameterless predicate
  bool param_value(PredicateId id, double arg, std::optional<bool>& state) const;
  void update_positions(const Belief& b);
  void update_opponents(const Belief& b);
  void update_offense(const Belief& b);
  bool offense_rule(const Belief& b) const;

  PredicatesConfig config_;
  PossessionTracker possession_;

  // The last update's inputs that parameterised calls need.
  bool ball_valid_ = false;
  Vec2 ball_m_;
  GameState game_;

  // Position states: nullopt until the ball is known.
  std::optional<bool> their_side_, our_side_, midfield_;
  std::optional<bool> their_corner_x_, our_corner_x_, corner_y_;
  std::map<int, bool> opponent_our_side_;  // by track id
  int opponents_our_side_ = 0;

  // offense: nullopt until first decided.
  std::optional<bool> offense_;
  std::optional<bool> offense_candidate_;
  sim::wire::Time offense_candidate_since_;
  bool restart_was_pending_ = false;
  bool restart_was_ours_ = false;
  // The taker of the last restart, credited with the ball when the restart ended.
  std::optional<std::pair<bool, sim::wire::Time>> restart_credit_;

  std::map<Key, std::optional<bool>> calls_;  // parameterised calls: their hysteresis state
};

}  // namespace stp::world

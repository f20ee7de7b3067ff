// Ball possession with memory (paper, section 2.2.2: "which team has possession of the ball";
// Table 6: our_ball, their_ball, loose_ball): who controls the ball now, which robot, and how
// long since each side last had it (offense and defense use that past, Table 6 and 5.2.1).
//
// A side claims the ball when its closest robot is near it and clearly closer than the other
// side's closest robot, or when tracking believes the unseen ball sits on one of its dribblers.
// Everything else is a loose ball, including a contest where both are equally near. To keep the
// answer from flickering with noise and with a ball bobbling on a dribbler:
//   - distance hysteresis: a side must come within enter_m to claim the ball, and keeps it
//     until its robot is farther than leave_m or the other side is clearly closer;
//   - a hold time: a new answer must be the raw answer for hold_s before it is taken.
//
//        enter_m  leave_m
//   robot ---|-------|----->  centre distance to the ball
//      claim ^       ^ lose (when holding)
#pragma once

#include <optional>

#include "sim/wire/time.h"
#include "stp/world/belief.h"

namespace stp::world {

enum class BallOwner { kLoose, kOurs, kTheirs };

const char* to_string(BallOwner o);

// "Never had it": the value of since_ours_s and since_theirs_s before the first possession.
inline constexpr double kNeverS = 1e9;

struct PossessionConfig {
  // Centre distance at which a robot claims the ball. A ball on the dribbler is about
  // 0.09 m (robot front) + 0.0215 m (ball radius) from the centre; 0.15 m leaves 4 cm for
  // tracking noise and for a ball bouncing off the dribbler bar.
  double enter_m = 0.15;
  // Centre distance beyond which the holder loses the ball: a dribbled ball wobbles a few
  // centimetres; a kicked ball (3.5 m/s) passes 0.2 m within two frames.
  double leave_m = 0.20;
  // "Clearly closest": a claimant must be this much closer than the other side's closest robot
  // (about half a ball diameter; a contested ball stays loose). The holder keeps the ball until
  // the other side is this much closer than it.
  double lead_m = 0.03;
  // A ball moving faster than this relative to the closest robot is passing it, not controlled
  // (a robot dribbling moves with its ball; 1 m/s is well above the tracking noise of ~0.2 m/s).
  // It applies to a claim only: the holder loses a kicked ball by distance.
  double max_claim_speed_mps = 1.0;
  // A change of owner must persist this long (three camera frames at 30 Hz): one noisy frame
  // never flips it, and a kick registers within a tenth of a second.
  double hold_s = 0.1;
  bool operator==(const PossessionConfig&) const = default;
};

struct PossessionState {
  BallOwner owner = BallOwner::kLoose;
  std::optional<int> our_robot;    // the own robot holding it, when ours
  std::optional<int> their_robot;  // the opponent track holding it, when theirs
  double since_ours_s = kNeverS;   // 0 while ours
  double since_theirs_s = kNeverS;
  std::optional<sim::wire::Time> last_ours;  // the last frame it was ours
  std::optional<sim::wire::Time> last_theirs;
  bool operator==(const PossessionState&) const = default;
};

class PossessionTracker {
 public:
  explicit PossessionTracker(const PossessionConfig& config = {}) : config_(config) {}

  // Once per frame; the belief's proximity must be filled in (WorldModel does).
  const PossessionState& update(const Belief& belief);
  const PossessionState& state() const { return state_; }

 private:
  // The answer of this frame alone, given the current owner (for the distance hysteresis).
  BallOwner raw_owner(const Belief& belief) const;

  PossessionConfig config_;
  PossessionState state_;
  BallOwner candidate_ = BallOwner::kLoose;  // a raw answer that differs from the owner
  sim::wire::Time candidate_since_;
};

}  // namespace stp::world

// Play opportunism (paper, section 5.3 and Fig. 6): every frame, whatever the play says, check
// whether some robot can take a very basic, high-value action quickly and with high probability
// of success; if so it does, and goes back to its role when the chance is gone. Two actions:
//   - shoot: the ball is at the robot's kicker and the goal is open from the ball, the robot
//     already facing inside the open interval (a kick now scores with probability score);
//   - clear: the ball is at the robot's kicker deep in our half, the robot faces up-field, and
//     there is no shot: kick it away from our goal.
// A chance found is kept while it lasts `hold_s` past the last frame it held, so that a one-frame
// dip in the aim score (noise) does not send the robot back mid-kick.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "stp/eval/aim.h"
#include "stp/world/belief.h"

namespace stp::plays {

struct OpportunismConfig {
  bool enabled = true;
  double ball_gap_m = 0.04;        // ball centre to the kicker point: "at the kicker"
  double min_shot_score = 0.85;    // aim score (probability the kick stays in the interval)
  double heading_margin_rad = 0.05;  // the heading must be this far inside the open interval
  double clear_zone_x_m = -0.5;    // clear only with the ball behind this x (team frame)
  double clear_max_heading_rad = 1.0;  // facing within this of +x
  double hold_s = 0.3;
  eval::AimConfig aim;
};

enum class Opportunity { kShoot, kClear };
const char* to_string(Opportunity o);

struct OpportunityChance {
  int robot_id = 0;
  Opportunity action = Opportunity::kShoot;
  double score = 0.0;
  bool operator==(const OpportunityChance&) const = default;
};

// The chance this frame, if any (the first robot by id when several have one).
std::optional<OpportunityChance> find_opportunity(const world::Belief& belief,
                                                  std::span<const int> robots,
                                                  const OpportunismConfig& config);

// find_opportunity with the hold: keeps a chance alive for hold_s after it was last seen.
class OpportunityMonitor {
 public:
  explicit OpportunityMonitor(const OpportunismConfig& config = {}) : config_(config) {}
  std::optional<OpportunityChance> update(const world::Belief& belief, std::span<const int> robots);

 private:
  OpportunismConfig config_;
  std::optional<OpportunityChance> current_;
  double last_seen_s_ = 0.0;
};

}  // namespace stp::plays

// A tactic: one robot's behaviour inside a play (paper, section 4.1 and Table 2). Each frame the
// tactic reads the belief, decides what its robot should do, and hands the skill layer a
// SkillRequest (which skill state machine, with which parameters, Table 1). Active tactics (the
// ones that handle the ball) also say when they are done, for the play's sequencing (section
// 5.3); every tactic estimates how long a given robot would take to start doing it, the cost
// role assignment minimises.
//
// A tactic object lives as long as its role keeps it; it may keep local state between frames
// (the last aim target for hysteresis, a sampled position). run() is called once per frame for
// the robot that holds it; estimated_time_s() may be called for any robot and changes nothing.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/wire/random_stream.h"
#include "sim/wire/vec2.h"
#include "stp/skills/skill_request.h"
#include "stp/skills/time_to_reach.h"
#include "stp/world/belief.h"

namespace stp::tactics {

using sim::wire::Vec2;

enum class TacticStatus {
  kInProgress,
  kSucceeded,  // an active tactic's goal was reached (the ball kicked toward the target, ...)
  kFailed,     // it can no longer be reached (the opponent took the ball, ...)
};

const char* to_string(TacticStatus s);

// Who plays which role and which opponent is which opponent role, for tactics that name them.
struct RoleBindings {
  // role_robot[n]: the robot id holding role n, if any.
  std::vector<std::optional<int>> role_robot;
  // opponent_track[n]: the opponent track id bound to opponent role n, if any.
  std::vector<std::optional<int>> opponent_track;

  std::optional<int> robot_of_role(int role) const {
    if (role < 0 || role >= static_cast<int>(role_robot.size())) return std::nullopt;
    return role_robot[static_cast<std::size_t>(role)];
  }
  std::optional<int> opponent_of_role(int orole) const {
    if (orole < 0 || orole >= static_cast<int>(opponent_track.size())) return std::nullopt;
    return opponent_track[static_cast<std::size_t>(orole)];
  }
};

struct TacticContext {
  const world::Belief& belief;
  int robot_id = 0;  // the robot running (or, for estimates, considered for) it
  const RoleBindings& roles;
  // The robot's own decision stream (sample-based evaluations; stp/plays/decision_streams.h).
  sim::wire::RandomStream& decisions;
};

// What the tactic shows in the log and the overlay (the paper's Fig. 5).
struct TacticDebug {
  std::optional<Vec2> aim_m;     // where the ball is meant to go
  std::optional<Vec2> target_m;  // where the robot is meant to be
  std::string note;              // a short reason, e.g. "aim goal", "dribble target"
  bool operator==(const TacticDebug&) const = default;
};

struct TacticOutput {
  skills::SkillRequest request;
  TacticStatus status = TacticStatus::kInProgress;
  TacticDebug debug;
};

class Tactic {
 public:
  virtual ~Tactic() = default;
  // The name as in Table 2 (`shoot`, `defend_line`).
  virtual std::string_view name() const = 0;
  // Active tactics handle the ball (Table 2's first list).
  virtual bool active() const = 0;
  virtual TacticOutput run(const TacticContext& ctx) = 0;
  // Seconds robot ctx.robot_id would need to take the tactic on from where it is now (to reach
  // its target or the ball); a large finite number when it cannot.
  virtual double estimated_time_s(const TacticContext& ctx) const = 0;
};

// The skill layer's drive-time estimate (skills/time_to_reach.h), used by most estimates.
using skills::kUnreachable_s;
using skills::time_to_reach;

}  // namespace stp::tactics

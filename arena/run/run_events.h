// The events of a run that a scenario's expectations are judged on (expect.h), recorded by the
// arena in the order they happen, each with its tick:
//  - from the game-quality tracker (ground truth, game_quality.h): a robot's new contact with the
//    ball (touch), a kick (with the kicking robot's tactic as its team last reported it), a shot,
//    a goal (with its kind: open_play, restart, deflection, own_goal);
//  - from ground truth: gap_open, when a team has the ball (its robot nearest the ball within
//    possession_distance_m of it) and the widest part of the goal mouth it attacks that no
//    opponent robot shadows from the ball grows to at least a width asked for (paper, Fig. 6: "a
//    gap opens on goal"); judged at every camera frame;
//  - from each acting team's report, read on the tick it processes a frame (what its log line
//    shows): a robot entering a skill (Table 11, Fig. 8), a robot's tactic changing, a play
//    starting or ending (with its result), and a role switch: during one play, the robot
//    holding a role changing from one robot to another (section 5.3, Fig. 7).
// Nothing flows back from here into the world or the teams: the log is the same without it.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arena/run/game_quality.h"
#include "sim/truth.h"
#include "sim/world.h"

namespace stp {
class Team;
}

namespace arena {

enum class RunEventKind {
  kTouch,
  kKick,
  kShot,
  kGoal,
  kGapOpen,
  kSkill,
  kTactic,
  kPlayStart,
  kPlayEnd,
  kRoleSwitch
};
// "touch", "kick", "shot", "goal", "gap_open", "skill", "tactic", "play_start", "play_end",
// "role_switch".
const char* to_string(RunEventKind kind);
std::optional<RunEventKind> run_event_kind(std::string_view name);

struct RunEvent {
  RunEventKind kind = RunEventKind::kTouch;
  std::int64_t tick = 0;
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  std::optional<int> robot;
  // skill: its name ("GotoBall"); tactic and kick: the tactic line; play_start and play_end:
  // the play; goal: its kind; shot: "on_target" or "off_target".
  std::string name;
  std::string result;           // play_end: "succeeded", "completed", "aborted" or "failed"
  int role = 0;                 // role_switch: the role number, from 1
  std::optional<int> previous;  // role_switch: the robot that held the role
  double width_m = 0.0;         // gap_open: the open width reached
  bool operator==(const RunEvent&) const = default;
};

class RunEventRecorder {
 public:
  // `gap_widths_m`: the widths gap_open events are recorded for (expect.h, gap_widths()).
  RunEventRecorder(const sim::WorldConfig& world, std::vector<double> gap_widths_m);

  // After each tick's quality observation: the tracker's new events.
  void observe_quality(const GameQualityTracker& quality);
  // At each camera frame: the gaps on goal.
  void observe_truth(const sim::WorldTruth& truth, const std::array<int, 2>& defended_goal_sign);
  // On the tick a team has processed a new frame: its report.
  void observe_team(sim::wire::TeamColour colour, const stp::Team& team, std::int64_t tick);

  const std::vector<RunEvent>& events() const { return events_; }

 private:
  struct TeamState {
    std::map<int, std::string> skill;   // by robot id
    std::map<int, std::string> tactic;  // by robot id
    std::optional<std::size_t> play;    // the running play's index into the history
    std::vector<std::optional<int>> roles;
    std::vector<bool> gap_open;  // by gap width
  };

  sim::WorldConfig world_;
  std::vector<double> gap_widths_m_;
  std::size_t quality_seen_ = 0;
  std::array<TeamState, 2> teams_;
  std::vector<RunEvent> events_;
};

// The widest part of the goal mouth at goal_sign * half_length that no robot of `blockers`
// shadows from the ball (a robot blocks a ray from the ball centre passing within a robot
// radius plus a ball radius of it), in metres along the goal line.
double open_goal_width_m(const sim::WorldTruth& truth, const sim::WorldConfig& world, int goal_sign,
                         sim::wire::TeamColour blockers);

}  // namespace arena

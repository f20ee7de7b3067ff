// One run of a scenario, tick by tick, with the perception loop of its teams (DESIGN.md
// section 3: the arena owns the clock and the order of events, everything runs on one thread in
// a fixed order). run_scenario() drives it to the end; `arena frame` stops
// it at a given instant to look through a team's camera.
//
// Before tick 0: robots and ball are placed; each perceiving team's camera is built and renders
// the empty field, and the team calibrates from it (game setup); unless an event at t = 0 is a
// referee command, the game runs as after a force start and the teams are given the force start
// 's' (listed in the first frame line's "delivered"); the log header is written.
// Then, for each tick `now`, handle_tick() does, in this order:
//   1. the scripted events of the tick, in file order (radio commands, referee, ball placement);
//   2. at a camera tick (now = k * period): the truth is taken once; each perceiving team's
//      camera captures frame k from it (or drops it) and queues it for now + vision latency;
//   3. each perceiving team (yellow, then blue) gets every frame due by now, oldest first, and
//      the radio packets an acting team returns are sent at once through its radio, but for the
//      robots the script has taken over (a scripted command for a robot of an acting team wins
//      over the team from that command on, so that the robot does not jitter between two
//      programs; the team's report still shows what it wanted);
//   4. the scripted commands due now are (re-)sent, and each perceiving team is told the ones
//      sent to its robots (the script stands in for its control layer, so its tracking predicts
//      those robots with their commands, as it would with its own);
//   5. at a camera tick: the frame line, with each perceiving team's belief at now, is written
//      and the beliefs are scored against the truth (perception_report.h).
// and step() runs one physics tick, hands the RefBox characters it delivered to every
// perceiving team, in order, and shows the tick's truth to the game-quality tracker
// (game_quality.h; nothing flows back from it into the world or the teams, so the log is the
// same without it). A frame captured at tick c with a latency of L ticks is therefore
// used at tick c + L, before that tick's frame line; with no latency, in its own tick.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "arena/log/match_log.h"
#include "arena/run/game_quality.h"
#include "arena/run/match_summary.h"
#include "arena/run/perceiving_team.h"
#include "arena/run/profile.h"
#include "arena/run/run_events.h"
#include "arena/run/scenario.h"
#include "sim/world.h"

namespace arena {

// The scripted events in the order they apply: by tick, file order within a tick.
class EventSchedule {
 public:
  EventSchedule(const std::vector<ScenarioEvent>& events, sim::wire::TickRate rate);
  // The events of tick `now`, each once.
  std::vector<const ScenarioEvent*> take_due(sim::wire::Time now);
  bool referee_at_start() const;

 private:
  struct Entry {
    std::int64_t tick;
    const ScenarioEvent* event;
  };
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
};

// The scripted robot commands, each re-sent every control period until the robot's next one.
class ScriptedRadio {
 public:
  explicit ScriptedRadio(std::int64_t period_ticks) : period_(period_ticks) {}
  void command(const RobotCommand& c, sim::wire::Time now);
  // A command has been scripted for this robot: the script drives it from then on.
  bool drives(sim::wire::TeamColour team, int robot_id) const;
  // Sends, per team in robot id order, the packets whose time has come; returns them by
  // wire::index(team).
  std::array<std::vector<sim::wire::RadioPacket>, 2> send_due(sim::World& world);

 private:
  struct Scripted {
    sim::wire::RadioPacket packet;
    sim::wire::Time next_send;
  };
  std::int64_t period_;
  std::map<std::pair<int, int>, Scripted> current_;  // by (team index, robot id)
};

// A run that starts from a moment of a logged match (`arena branch`, docs/branch.md) instead of
// the scenario's placements and start: the world takes up `world` (its clock included), and each
// perceiving team, after its setup, its warm start (by wire::index; none: it starts cold). No
// force start is given; the run lasts the scenario's duration_s from that moment.
struct RunStart {
  sim::WorldState world;
  std::array<std::optional<stp::WarmStart>, 2> teams;
};

class ScenarioRun {
 public:
  // `scenario`, `sink` and `start` (when given) must outlive the run.
  ScenarioRun(const Scenario& scenario, std::uint64_t seed, LogSink& sink,
              const RunStart* start = nullptr);
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  // Steps 1 to 5 above for the current tick.
  void handle_tick();
  // The current tick is the last one (that of the last frame line).
  // The current tick is the last one: that of the last frame line (duration_s), or, for a
  // scenario that starts as a match, the first camera tick after the match ended.
  bool at_end() const;
  // One physics tick; RefBox characters go to the teams.
  void step();
  // The summary, with the log digest and the perception reports; call once, at the end.
  MatchSummary finish();

  const sim::World& world() const { return world_; }
  std::int64_t end_tick() const { return end_tick_; }
  // The perceiving team of a colour, or nothing for a team set up as "none".
  PerceivingTeam* team(sim::wire::TeamColour colour);
  // The camera of a perceiving team, or nothing for a team set up as "none".
  sim::CameraLink* camera(sim::wire::TeamColour colour) { return world_.camera(colour); }

 private:
  void apply(const ScenarioEvent& event);
  void observe_quality();

  Stopwatch total_;  // first: the whole run, setup included
  const Scenario& scenario_;
  std::uint64_t seed_;
  sim::World world_;
  std::int64_t period_;
  std::int64_t end_tick_;
  EventSchedule schedule_;
  ScriptedRadio radio_;
  MatchLog log_;
  std::vector<std::unique_ptr<PerceivingTeam>> teams_;  // yellow first
  RunProfile profile_;
  GameQualityTracker quality_;
  RunEventRecorder events_;         // for the scenario's expectations, when it has any
  sim::WorldTruth tick_truth_;      // reused every tick
  std::size_t quality_events_ = 0;  // referee events the tracker has seen
  std::array<std::int64_t, 2> report_frames_{-1, -1};  // a team's last report the tracker read
  std::optional<sim::wire::Time> end_heard_;           // when the teams were told the match ended
};

}  // namespace arena

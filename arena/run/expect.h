// A scenario's "expect" section: what counts as the scenario's behaviour having happened, as a
// few typed event predicates in a sequence with time windows, judged by the arena after the run
// from the events it recorded (run_events.h: ground truth and the teams' reports). It lets a
// scenario state a claim of the paper (Fig. 5 to 8, section 6) as a checkable criterion:
//
//   "expect": [{"name": "deflection_goal",
//               "description": "a goal by deflection within 1.0 s of the pass kick",
//               "sequence": [{"event": "kick", "team": "yellow", "tactic": "pass"},
//                            {"event": "goal", "team": "yellow", "kind": "deflection",
//                             "within_s": 1.0}],
//               "forbid": [{"event": "touch", "team": "blue"}]}]
//
// A criterion is met when its steps' events occur in order, each step (after the first) at most
// its within_s after the previous step's event, with no forbidden event between the first step
// and the last. The earliest such occurrence (by its first event) is reported. The event kinds,
// their keys and ranges are in docs/scenario-format.md ("Expectations").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/io/json_reader.h"
#include "arena/run/run_events.h"
#include "sim/wire/time.h"

namespace arena {

// One event of the run that a step or a forbid entry asks for.
struct EventPredicate {
  RunEventKind kind = RunEventKind::kTouch;
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  std::optional<int> robot;  // a robot id; none: any robot
  bool same_robot = false;   // "robot": "same": the robot of the previous step's event
  std::string name;          // skill, tactic (first word), play, goal kind or play result; "": any
  int role = 0;              // role_switch: the role number (from 1); 0: any
  std::optional<bool> on_target;  // shot
  double min_width_m = 0.0;       // gap_open: the open part of the goal mouth
  bool operator==(const EventPredicate&) const = default;
};

struct ExpectStep {
  EventPredicate event;
  std::optional<double> within_s;  // after the previous step's event; none: any time later
  bool operator==(const ExpectStep&) const = default;
};

struct ExpectCriterion {
  std::string name;
  std::string description;
  std::vector<ExpectStep> sequence;    // at least one step
  std::vector<EventPredicate> forbid;  // none of these between the first step and the last
  bool operator==(const ExpectCriterion&) const = default;
};

// The verdict on one criterion: the matched events, one per step, when met.
struct ExpectResult {
  std::string name;
  std::string description;
  bool met = false;
  std::vector<RunEvent> steps;
  std::vector<double> step_s;  // the time of each step's event
  double start_s = 0.0;        // the first step's event, when met
  double end_s = 0.0;          // the last step's
  double duration_s() const { return end_s - start_s; }
};

// Reads the "expect" array of a scenario (absent: none). `duration_s` bounds every within_s,
// `robots` (robots_per_team) every robot id. Throws InputError naming the file and the key.
std::vector<ExpectCriterion> read_expect(JsonReader& scenario, double duration_s, int robots);

// The gap widths that the criteria's gap_open predicates ask about, each once, ascending.
std::vector<double> gap_widths(const std::vector<ExpectCriterion>& criteria);

// Judges one criterion over the run's events (in the order they happened).
ExpectResult evaluate(const ExpectCriterion& criterion, const std::vector<RunEvent>& events,
                      sim::wire::TickRate rate);
bool matches(const EventPredicate& p, const RunEvent& e, std::optional<int> previous_robot);

// "expect" of summary.json (docs/log-format.md).
Json to_json(const ExpectResult& result);

}  // namespace arena

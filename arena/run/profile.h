// Wall-clock profile of a run (DESIGN.md section 3: what a team's thinking costs in wall time
// is measured and reported, never fed back into the match): where the time of a
// full-pixel match goes. Only the arena reads the clock; the
// figures go to summary.json and the CLI, never into the log, so they cannot break the
// determinism contract.
#pragma once

#include <chrono>
#include <cstdint>

#include "arena/io/json_reader.h"

namespace arena {

// Seconds of wall time spent in each part of a run, summed over the run.
struct RunProfile {
  double setup_s = 0.0;     // cameras built, empty-field frames rendered, calibration
  double physics_s = 0.0;   // sim::World::step (physics, robots, radio, referee)
  double render_s = 0.0;    // camera frames rendered (or detections drawn) for the teams
  double vision_s = 0.0;    // the teams' vision on delivered frames
  double tracking_s = 0.0;  // the teams' tracking and thinking, and their beliefs for the log
  double log_s = 0.0;       // frame lines written and scored against the truth
  double total_s = 0.0;     // the whole run, these parts and the rest (events, scheduling)
};

// Per team: what its perception cost.
struct PerceptionTiming {
  double setup_s = 0.0;
  double render_s = 0.0;
  double vision_s = 0.0;
  double tracking_s = 0.0;
  std::int64_t captured = 0;   // frames the camera took (dropped ones not counted)
  std::int64_t dropped = 0;    // frames the camera dropped
  std::int64_t processed = 0;  // frames delivered to the team
};

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  // Seconds since the start or the previous lap; starts the next lap.
  double lap_s() {
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

Json to_json(const RunProfile& profile);

}  // namespace arena

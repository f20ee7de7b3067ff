// The faults of one team's camera (fault_config.h): blackout windows, frame-drop bursts and
// bumps. The camera link asks at each capture whether the frame is lost to a fault and whether
// the camera has been knocked to a new pose since the last capture.
//
// Randomness: each frame-drop burst draws from its own stream, "faults/frame_drops/<index>" of
// the match seed, one draw per frame captured inside its window; a blackout draws nothing, nor
// does a frame outside every window, so the camera's own stream and every other are untouched.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim/fault_config.h"
#include "sim/wire/camera_model.h"
#include "sim/wire/random_stream.h"
#include "sim/wire/team_colour.h"
#include "sim/wire/time.h"

namespace sim {

class CameraFaults {
 public:
  CameraFaults() = default;
  // The faults of `team`'s camera among `faults`; `model` is the camera's pose before any bump.
  CameraFaults(const FaultConfig& faults, wire::TeamColour team, const wire::CameraModel& model,
               wire::TickRate rate, std::uint64_t match_seed);

  // Whether the frame captured at `capture` is lost to a blackout or a drop burst.
  bool lost(wire::Time capture);
  // The camera's new pose when a bump has come by `now` since the last call, else nothing.
  std::optional<wire::CameraModel> bumped(wire::Time now);

 private:
  struct Window {
    std::int64_t start_tick = 0, end_tick = 0;  // [start, end)
    double drop_rate = 1.0;                     // 1: a blackout, no draw
    std::optional<wire::RandomStream> stream;
  };
  struct Bump {
    std::int64_t tick = 0;
    CameraBump shift;
  };
  std::vector<Window> windows_;
  std::vector<Bump> bumps_;  // by time
  std::size_t next_bump_ = 0;
  wire::CameraModel model_;
};

// `model` moved and tilted by `bump`.
wire::CameraModel bumped_model(wire::CameraModel model, const CameraBump& bump);

}  // namespace sim

// What a team's camera saw at an instant of a scenario (`arena frame`): the
// scenario is run with its teams as specified up to t (the tick nearest t; that tick's events,
// captures and deliveries included), then the team's camera renders the truth at t
// (sim::Camera::render: noise, but no drop decision) and the frame is turned into RGB.
//
// The camera is the team's own, in the state the run left it, when the team perceives through
// pixels; otherwise (a "none" team, or the detections mode) a camera is built from the match
// seed's "<colour>/camera" stream, as a perceiving team's would be. With the overlay, the
// team's vision (a stp::vision::Vision with the idle team's config) processes the frame through
// the team's calibrated camera model; a team that has not calibrated (not perceiving through
// pixels) calibrates first from an empty-field frame of that camera, as at game setup.
#pragma once

#include <cstdint>

#include "arena/io/json_reader.h"
#include "arena/io/png_writer.h"
#include "arena/run/scenario.h"
#include "sim/wire/team_colour.h"

namespace arena {

struct TeamViewRequest {
  double t_s = 0.0;  // in [0, the scenario's duration_s]
  sim::wire::TeamColour team = sim::wire::TeamColour::kYellow;
  bool overlay = false;
};

// The image; an InputError (naming --t) when t is outside the scenario.
Result<RgbImage> render_team_view(const Scenario& scenario, std::uint64_t seed,
                                  const TeamViewRequest& request);

}  // namespace arena

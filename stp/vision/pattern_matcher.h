// Reading an own robot's id and orientation from its markers (paper, section 2.2.1: "with
// knowledge of each robot's unique marker layout, high-level vision finds each robot in the
// image and determines its position and orientation").
//
// The markers found around a centre marker are matched to the pattern set's slots: for every
// way of assigning slots to detected markers (at least two), the rigid motion that best maps
// the slot layout onto the detections is found in closed form (2-D Procrustes, with the centre
// marker as a point of its own), and the assignment with the smallest residual wins: the
// layout is asymmetric, so its geometry alone gives the orientation. The paints seen at the
// matched slots then name the id; an id is reported only when exactly one robot's pattern
// agrees with every matched slot.
#pragma once

#include <optional>
#include <span>

#include "sim/wire/marker_pattern.h"
#include "sim/wire/paint.h"
#include "sim/wire/vec2.h"

namespace stp::vision {

struct MarkerSeen {
  sim::wire::Vec2 pos_m;  // on the robot-top plane, field frame
  sim::wire::Paint paint = sim::wire::Paint::kPink;
};

struct PatternMatch {
  int id = 0;
  sim::wire::Vec2 pos_m;     // the robot's centre
  double theta_rad = 0.0;    // its heading
  double fit_error_m = 0.0;  // RMS distance between the fitted layout and the detections
  int markers_matched = 0;
};

std::optional<PatternMatch> match_pattern(sim::wire::Vec2 centre_m,
                                          std::span<const MarkerSeen> markers,
                                          const sim::wire::PatternSet& pattern);

}  // namespace stp::vision

// Sample-based target positions (paper, section 4.3, "Target Position Evaluation"): points
// drawn uniformly from a region, an objective evaluated at each, and the previous target kept
// while its value is within alpha standard deviations (of the sampled values) of the best, so
// that a receiver settles on a quasi-static, near-optimal point its teammate can aim at.
// Regions are the play language's `{R c1 c2 width}` (a rectangle around the segment c1-c2,
// `width` across) and `{C c r}` (a disc) (DESIGN.md section 6). Samples come from the stream
// passed in (the team's decision stream, DESIGN.md section 4), so a run is reproducible.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <variant>

#include "sim/wire/random_stream.h"
#include "stp/eval/aim.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct RectRegion {
  Segment axis;          // the rectangle's centre line
  double width_m = 0.0;  // across the axis
  bool operator==(const RectRegion&) const = default;
};
struct CircleRegion {
  Circle disc;
  bool operator==(const CircleRegion&) const = default;
};
using Region = std::variant<RectRegion, CircleRegion>;

// A point drawn uniformly from the region (two draws from the stream).
Vec2 sample_point(const Region& region, sim::wire::RandomStream& rng);

struct SampleConfig {
  int samples = 50;    // per evaluation; a few tens keep it cheap enough to run many times
  double alpha = 1.0;  // keep the previous target within alpha sample deviations of the best
  bool operator==(const SampleConfig&) const = default;
};

struct SampledTarget {
  Vec2 target_m;
  double value = 0.0;
  double best_value = 0.0;  // of the best fresh sample
  double value_std = 0.0;   // of the fresh samples' values
  bool kept_previous = false;
  bool operator==(const SampledTarget&) const = default;
};

using Objective = std::function<double(Vec2)>;

// nullopt only when config.samples < 1 and there is no previous target.
std::optional<SampledTarget> sample_target(const Region& region, const Objective& objective,
                                           const SampleConfig& config, sim::wire::RandomStream& rng,
                                           std::optional<Vec2> previous_target_m = std::nullopt);

// The objective of receiving a pass to shoot (section 4.3): the open fraction of the goal
// from the point times the open fraction of the pass lane from the ball (a segment of
// `reception_half_width_m` either side of the point, across the pass), minus a penalty per
// metre of pass length. Obstacles are the robots in the way (not the receiver itself).
double receive_pass_value(Vec2 point, Vec2 ball, const Segment& goal,
                          std::span<const Circle> obstacles, double reception_half_width_m,
                          double penalty_per_m);

}  // namespace stp::eval

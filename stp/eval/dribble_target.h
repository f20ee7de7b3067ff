// The best point to dribble the ball toward to get a shot (paper, section 4.3, "Target Position
// Evaluation": "the best location to dribble toward to get a shot on goal"; Table 3, line 16:
// `evaluation.findBestDribbleTarget()`). Sample-based, as the paper's target evaluations are
// (eval::sample_target, with the previous target kept while it is alpha-near-optimal): points
// are drawn from a region (around the ball for shoot, the play's region for dribble_to_shoot)
// and each is valued
//
//     value(p) = open(p) - distance_weight * |p - ball| - sum over opponents of
//                opponent_weight * max(0, 1 - |p - o| / opponent_radius)
//
// with open(p) the widest open angle from p through the goal mouth (eval::aim; radians), so a
// point with a clear shot wins unless it is far away or crowded by opponents who would take the
// ball on the way. Points are first made legal for the ball: inside the walls by wall_margin_m
// (the robot behind the ball must fit) and out of both defense areas grown by defense_margin_m
// (SSL 2004: attackers stay out of theirs, everyone but the goalie out of ours); a sample is
// valued and returned where it would really be, so illegal samples neither win nor widen the
// spread that alpha scales.
#pragma once

#include <optional>
#include <span>

#include "sim/wire/field_geometry.h"
#include "sim/wire/random_stream.h"
#include "stp/eval/aim.h"
#include "stp/eval/sample_target.h"
#include "stp/eval/shapes.h"

namespace stp::eval {

struct DribbleTargetConfig {
  SampleConfig sampling;
  // Radians of open angle one metre of dribbling is worth: a point 1 m away must offer about
  // 6 degrees more of goal than one at the ball (dribbling is slow and risks the ball).
  double distance_weight_per_m = 0.1;
  // An opponent within this of a point takes the ball there; the cost falls linearly to zero.
  double opponent_radius_m = 0.4;
  double opponent_weight_rad = 0.2;  // cost of an opponent on the point itself
  double wall_margin_m = 0.15;       // ball centre to wall: room for the robot behind it
  double defense_margin_m = 0.12;    // ball centre to a defense area: the robot stays out
  AimConfig aim;
  bool operator==(const DribbleTargetConfig&) const = default;
};

// The inputs of one evaluation. `obstacles`: robots that can block a shot from a point (not the
// dribbler itself), inflated by the ball's radius; `opponents`: opponent centres.
struct DribbleScene {
  Vec2 ball;
  Segment goal;
  std::span<const Circle> obstacles;
  std::span<const Vec2> opponents;
  sim::wire::FieldGeometry field;
};

// `p` moved to the nearest point where the ball may be dribbled to (see the header comment).
Vec2 legal_dribble_point(Vec2 p, const sim::wire::FieldGeometry& field,
                         const DribbleTargetConfig& config);

// The objective at `p` (taken as it is; legal_dribble_point first if it matters).
double dribble_value(Vec2 p, const DribbleScene& scene, const DribbleTargetConfig& config);

// The best legal point of `region`, or the previous target when it is alpha-near-optimal. Draws
// config.sampling.samples points (two draws each) from `rng`. nullopt only when
// config.sampling.samples < 1 and there is no previous target.
std::optional<SampledTarget> dribble_target(const DribbleScene& scene, const Region& region,
                                            const DribbleTargetConfig& config,
                                            sim::wire::RandomStream& rng,
                                            std::optional<Vec2> previous_target_m = std::nullopt);

}  // namespace stp::eval

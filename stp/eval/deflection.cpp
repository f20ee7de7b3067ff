// Deflection evaluation (paper, section 4.3, Table 3); see deflection.h.
#include "stp/eval/deflection.h"

#include <algorithm>
#include <cmath>

namespace stp::eval {

Segment reception_segment(Vec2 from, Vec2 receiver, double half_width_m) {
  const Vec2 pass = receiver - from;
  const double len = pass.norm();
  // Without a pass direction the segment lies along y (any choice; callers reject it first).
  const Vec2 across = len > 0.0 ? Vec2{-pass.y, pass.x} / len : Vec2{0.0, 1.0};
  return {receiver + across * half_width_m, receiver - across * half_width_m};
}

std::optional<DeflectionResult> deflection(Vec2 ball, Vec2 teammate, const Segment& goal,
                                           std::span<const Circle> obstacles,
                                           const DeflectionConfig& config,
                                           std::optional<Vec2> previous_aim_m) {
  const Vec2 pass = teammate - ball;
  const double pass_len = pass.norm();
  if (pass_len < config.min_pass_m) return std::nullopt;

  const Segment reception = reception_segment(ball, teammate, config.reception_half_width_m);
  const std::optional<AimResult> lane =
      aim(ball, reception, obstacles, config.pass_aim, previous_aim_m);
  if (!lane) return std::nullopt;
  const std::optional<AimResult> shot = aim(teammate, goal, obstacles, config.shot_aim);
  if (!shot) return std::nullopt;

  const Vec2 shot_dir = shot->target_m - teammate;
  const double shot_len = shot_dir.norm();
  if (shot_len <= 0.0) return std::nullopt;
  const double c = std::clamp((pass / pass_len).dot(shot_dir / shot_len), -1.0, 1.0);
  const double angle = std::acos(c);
  if (angle > config.max_angle_rad) return std::nullopt;

  DeflectionResult r;
  r.aim_m = lane->target_m;
  r.aim_half_width_rad = lane->width_rad / 2;
  r.shot_target_m = shot->target_m;
  r.pass_score = lane->score;
  r.shot_score = shot->score;
  r.angle_rad = angle;
  r.turn_factor = std::cos(angle / 2);
  r.score = r.pass_score * r.shot_score * r.turn_factor;
  return r;
}

}  // namespace stp::eval

// Aim evaluation by angular sweep (paper, section 4.3); see aim.h for the geometry.
#include "stp/eval/aim.h"

#include "sim/wire/angle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stp::eval {
namespace {

// Angles are measured relative to the bisector of the segment's span, so the span is
// [-half, half] with half < pi/2 and no interval wraps around +-pi.
struct SpanFrame {
  Vec2 bisector;  // unit
  double reference_rad = 0.0;
  double half_rad = 0.0;
};

double relative_angle(Vec2 unit_reference, Vec2 v) {
  return std::atan2(unit_reference.cross(v), unit_reference.dot(v));
}

std::optional<SpanFrame> span_frame(Vec2 from, const Segment& target) {
  const Vec2 to_a = target.a - from, to_b = target.b - from;
  const double da = to_a.norm(), db = to_b.norm();
  // On the segment's line (or at an end) the segment has no angular span to shoot through.
  if (da <= 0.0 || db <= 0.0 || std::abs(to_a.cross(to_b)) <= 1e-12 * da * db) return std::nullopt;
  const Vec2 sum = to_a / da + to_b / db;
  const double n = sum.norm();
  if (n <= 0.0) return std::nullopt;
  SpanFrame f;
  f.bisector = sum / n;
  f.reference_rad = std::atan2(f.bisector.y, f.bisector.x);
  f.half_rad = std::abs(relative_angle(f.bisector, to_a));
  return f;
}

// True when the whole disc lies beyond the segment's line, seen from `from`: it cannot stop a
// ball before the ball has crossed the segment.
bool beyond_segment(Vec2 from, const Segment& target, const Circle& c) {
  const Vec2 e = target.b - target.a;
  const Vec2 n = Vec2{-e.y, e.x} / e.norm();
  const double side_of_from = n.dot(from - target.a);
  const double side_of_centre = n.dot(c.centre_m - target.a);
  const double far = side_of_from > 0 ? -side_of_centre : side_of_centre;
  return far > c.radius_m;
}

struct Shadow {
  double lo = 0.0, hi = 0.0;
};

// The obstacles' shadows clipped to the span, in relative angles. nullopt when an obstacle
// covers `from` (every direction is blocked).
std::optional<std::vector<Shadow>> shadows(Vec2 from, const Segment& target,
                                           std::span<const Circle> obstacles, const SpanFrame& f) {
  std::vector<Shadow> out;
  out.reserve(obstacles.size());
  for (const Circle& c : obstacles) {
    const Vec2 v = c.centre_m - from;
    const double d = v.norm();
    if (d <= c.radius_m) return std::nullopt;
    if (beyond_segment(from, target, c)) continue;
    const double phi = relative_angle(f.bisector, v);
    const double half = std::asin(c.radius_m / d);
    const double lo = std::max(phi - half, -f.half_rad), hi = std::min(phi + half, f.half_rad);
    if (lo < hi) out.push_back({lo, hi});
  }
  std::sort(out.begin(), out.end(), [](const Shadow& l, const Shadow& r) {
    return l.lo < r.lo || (l.lo == r.lo && l.hi < r.hi);
  });
  return out;
}

// Where the ray from `from` at absolute angle `direction` meets the segment's line, clamped to
// the segment (the direction is inside the span, so the clamp only absorbs rounding).
Vec2 point_on_segment(Vec2 from, double direction, const Segment& target) {
  const Vec2 d{std::cos(direction), std::sin(direction)};
  const Vec2 e = target.b - target.a;
  const double denom = e.cross(d);
  if (denom == 0.0) return target.midpoint();
  // from + t d = a + s e; crossing both sides with d leaves s.
  const double s = std::clamp((from - target.a).cross(d) / denom, 0.0, 1.0);
  return target.a + e * s;
}

double kick_success(double width, double sigma) {
  if (sigma <= 0.0) return 1.0;
  return std::erf(width / (2.0 * std::numbers::sqrt2 * sigma));
}

}  // namespace

std::vector<AngleInterval> open_intervals(Vec2 from, const Segment& target,
                                          std::span<const Circle> obstacles,
                                          const AimConfig& config) {
  std::vector<AngleInterval> open;
  const std::optional<SpanFrame> f = span_frame(from, target);
  if (!f) return open;
  const auto blocked = shadows(from, target, obstacles, *f);
  if (!blocked) return open;
  const auto emit = [&](double lo, double hi) {
    if (hi - lo > config.min_open_width_rad) {
      const double abs_lo = sim::wire::wrap_angle(f->reference_rad + lo);
      open.push_back({abs_lo, abs_lo + (hi - lo)});
    }
  };
  double cursor = -f->half_rad;
  for (const Shadow& s : *blocked) {
    if (s.lo > cursor) emit(cursor, s.lo);
    cursor = std::max(cursor, s.hi);
  }
  emit(cursor, f->half_rad);
  return open;
}

std::optional<AimResult> aim(Vec2 from, const Segment& target, std::span<const Circle> obstacles,
                             const AimConfig& config, std::optional<Vec2> previous_target_m) {
  const std::vector<AngleInterval> open = open_intervals(from, target, obstacles, config);
  if (open.empty()) return std::nullopt;
  const std::optional<SpanFrame> f = span_frame(from, target);

  std::size_t best = 0;
  for (std::size_t i = 1; i < open.size(); ++i) {
    if (open[i].width_rad() > open[best].width_rad()) best = i;
  }
  std::size_t chosen = best;
  bool kept = false;
  if (previous_target_m && *previous_target_m != from) {
    const Vec2 v = *previous_target_m - from;
    const double dir = std::atan2(v.y, v.x);
    for (std::size_t i = 0; i < open.size(); ++i) {
      // Unwrap the previous direction next to the interval before comparing.
      const double off = sim::wire::wrap_angle(dir - open[i].lo_rad);
      const bool inside = off >= 0.0 && off <= open[i].width_rad();
      if (inside && open[i].width_rad() + config.hysteresis_rad >= open[best].width_rad()) {
        chosen = i;
        kept = true;
        break;
      }
    }
  }

  AimResult r;
  r.interval = open[chosen];
  r.direction_rad = sim::wire::wrap_angle(r.interval.centre_rad());
  r.target_m = point_on_segment(from, r.direction_rad, target);
  r.width_rad = r.interval.width_rad();
  r.span_rad = 2.0 * f->half_rad;
  r.score = kick_success(r.width_rad, config.kick_direction_std_rad);
  r.kept_previous = kept;
  return r;
}

}  // namespace stp::eval

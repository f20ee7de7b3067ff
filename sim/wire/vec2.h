// A plain 2-D vector in metres (or metres per second) for the world frame of DESIGN.md
// section 5: origin at the field centre, x along the length, y to the left of +x.
#pragma once

#include <cmath>

namespace sim::wire {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  bool operator==(const Vec2&) const = default;
  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  Vec2 operator/(double s) const { return {x / s, y / s}; }
  Vec2 operator-() const { return {-x, -y}; }
  Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
  double cross(Vec2 o) const { return x * o.y - y * o.x; }
  // sqrt rather than std::hypot: no overflow is possible at field scale, and hypot is slow.
  double norm() const { return std::sqrt(x * x + y * y); }
  double squared_norm() const { return x * x + y * y; }
  // Rotated counter-clockwise by `angle_rad`.
  Vec2 rotated(double angle_rad) const {
    const double c = std::cos(angle_rad), s = std::sin(angle_rad);
    return {c * x - s * y, s * x + c * y};
  }
};

inline Vec2 operator*(double s, Vec2 v) {
  return v * s;
}

}  // namespace sim::wire

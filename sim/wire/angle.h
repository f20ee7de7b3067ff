// Angles wrapped to (-pi, pi]: the one convention of the project for headings and angle
// differences, on both sides of the wall (the world's log, the teams' filters and control).
#pragma once

#include <cmath>
#include <numbers>

namespace sim::wire {

inline double wrap_angle(double rad) {
  const double two_pi = 2 * std::numbers::pi;
  double a = std::remainder(rad, two_pi);  // [-pi, pi]
  if (a <= -std::numbers::pi) a += two_pi;
  return a;
}

}  // namespace sim::wire

// One-dimensional Gaussians along a segment and their product, the blending rule of the
// paper's line defense (section 4.3: "When these two Gaussian functions are multiplied, the
// result represents a smooth blending between the two alternatives"). The product of
// N(m1, v1) and N(m2, v2) is, up to scale, N((m1 v2 + m2 v1) / (v1 + v2), v1 v2 / (v1 + v2))
// (e.g. Bromiley, "Products and convolutions of Gaussian probability density functions",
// 2003), so its argmax is that mean: no sampling of the density is needed.
#pragma once

#include <optional>

namespace stp::eval {

// Along a segment, measured from its first end, in metres.
struct LineGaussian {
  double mean_m = 0.0;
  double variance_m2 = 0.0;
  bool operator==(const LineGaussian&) const = default;
};

// The static-kick part, the interception part (absent when the ball does not come), and what
// their product gave: the weight is the interception's share of the blended mean,
// v_static / (v_static + v_intercept), 0 without interception and toward 1 as it sharpens.
struct DefenseBlend {
  LineGaussian static_kick;
  std::optional<LineGaussian> intercept;
  double intercept_weight = 0.0;
  LineGaussian blended;
  bool operator==(const DefenseBlend&) const = default;
};

inline DefenseBlend blend(const LineGaussian& static_kick,
                          const std::optional<LineGaussian>& intercept) {
  DefenseBlend b{static_kick, intercept, 0.0, static_kick};
  if (!intercept) return b;
  const double vs = static_kick.variance_m2, vi = intercept->variance_m2;
  if (vs + vi <= 0.0) return b;  // both exact: the static point is already fully determined
  b.intercept_weight = vs / (vs + vi);
  b.blended.mean_m =
      static_kick.mean_m + b.intercept_weight * (intercept->mean_m - static_kick.mean_m);
  b.blended.variance_m2 = vs * vi / (vs + vi);
  return b;
}

}  // namespace stp::eval

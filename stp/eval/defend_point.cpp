// Point defense on the line from the guarded point to the threat (paper, section 4.3).
#include "stp/eval/defend_point.h"

#include <algorithm>

namespace stp::eval {

std::optional<PointDefense> defend_point(Vec2 guarded_m, Vec2 threat_m, double min_m, double max_m,
                                         double stand_off_m) {
  const Vec2 v = threat_m - guarded_m;
  const double d = v.norm();
  if (d <= 0.0) return std::nullopt;
  const double radius = std::min(d - stand_off_m, max_m);
  if (radius < min_m) return std::nullopt;
  return PointDefense{guarded_m + v * (radius / d), radius};
}

}  // namespace stp::eval

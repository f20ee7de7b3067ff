// Pattern matching by 2-D Procrustes over slot assignments; see pattern_matcher.h.
#include "stp/vision/pattern_matcher.h"

#include <cmath>
#include <limits>
#include <vector>

namespace stp::vision {

namespace {

using sim::wire::Vec2;

struct Fit {
  Vec2 translation;
  double theta = 0.0;
  double rms = std::numeric_limits<double>::infinity();
};

// The rotation and translation taking `model` points onto `seen` points in least squares.
Fit procrustes(std::span<const Vec2> model, std::span<const Vec2> seen) {
  const double n = static_cast<double>(model.size());
  Vec2 cm, cs;
  for (size_t i = 0; i < model.size(); ++i) cm += model[i], cs += seen[i];
  cm = cm / n, cs = cs / n;
  double dot = 0, cross = 0;
  for (size_t i = 0; i < model.size(); ++i) {
    const Vec2 a = model[i] - cm, b = seen[i] - cs;
    dot += a.dot(b);
    cross += a.cross(b);
  }
  Fit f;
  f.theta = std::atan2(cross, dot);
  f.translation = cs - cm.rotated(f.theta);
  double sum2 = 0;
  for (size_t i = 0; i < model.size(); ++i) {
    sum2 += (model[i].rotated(f.theta) + f.translation - seen[i]).squared_norm();
  }
  f.rms = std::sqrt(sum2 / n);
  return f;
}

struct Assignment {
  std::vector<int> marker_of_slot;  // -1: slot not seen
  Fit fit;
  double score = std::numeric_limits<double>::infinity();
};

// Each matched marker earns this much (metres of residual): a full match beats a partial one
// unless the full one fits much worse, as when a stray blob is taken for a marker.
constexpr double kMarkerBonusM = 0.002;

// Depth-first over injective slot -> marker assignments (a few dozen for three slots).
void search(const sim::wire::PatternSet& pattern, Vec2 centre, std::span<const MarkerSeen> seen,
            std::vector<int>& current, std::vector<bool>& used, Assignment& best) {
  const size_t slot = current.size();
  if (slot == pattern.slots.size()) {
    std::vector<Vec2> model{{0, 0}}, observed{centre};
    for (size_t s = 0; s < current.size(); ++s) {
      if (current[s] < 0) continue;
      model.push_back(pattern.slots[s].offset_m);
      observed.push_back(seen[current[s]].pos_m);
    }
    if (model.size() < 3) return;  // the centre and at least two markers fix the orientation
    const Fit f = procrustes(model, observed);
    const double score = f.rms - kMarkerBonusM * static_cast<double>(model.size());
    if (score < best.score) best = {current, f, score};
    return;
  }
  for (int m = -1; m < static_cast<int>(seen.size()); ++m) {
    if (m >= 0 && used[m]) continue;
    if (m >= 0) used[m] = true;
    current.push_back(m);
    search(pattern, centre, seen, current, used, best);
    current.pop_back();
    if (m >= 0) used[m] = false;
  }
}

// The one id whose pattern agrees with every matched slot's paint, if there is exactly one.
std::optional<int> identify(const sim::wire::PatternSet& pattern, const Assignment& a,
                            std::span<const MarkerSeen> seen) {
  std::optional<int> id;
  for (size_t robot = 0; robot < pattern.robots.size(); ++robot) {
    bool agrees = true;
    for (size_t s = 0; s < a.marker_of_slot.size() && agrees; ++s) {
      const int m = a.marker_of_slot[s];
      agrees =
          m < 0 || (s < pattern.robots[robot].size() && pattern.robots[robot][s] == seen[m].paint);
    }
    if (!agrees) continue;
    if (id) return std::nullopt;  // ambiguous
    id = static_cast<int>(robot);
  }
  return id;
}

}  // namespace

std::optional<PatternMatch> match_pattern(Vec2 centre_m, std::span<const MarkerSeen> markers,
                                          const sim::wire::PatternSet& pattern) {
  if (pattern.slots.empty() || markers.size() < 2) return std::nullopt;
  Assignment best;
  best.marker_of_slot.assign(pattern.slots.size(), -1);
  std::vector<int> current;
  std::vector<bool> used(markers.size(), false);
  search(pattern, centre_m, markers, current, used, best);
  if (!std::isfinite(best.fit.rms)) return std::nullopt;
  const auto id = identify(pattern, best, markers);
  if (!id) return std::nullopt;
  PatternMatch m;
  m.id = *id;
  m.pos_m = best.fit.translation;
  m.theta_rad = best.fit.theta;
  m.fit_error_m = best.fit.rms;
  for (int s : best.marker_of_slot) m.markers_matched += s >= 0 ? 1 : 0;
  return m;
}

}  // namespace stp::vision

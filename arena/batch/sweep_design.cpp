// The sample designs of a sweep; see sweep_design.h.
#include "arena/batch/sweep_design.h"

#include <numeric>
#include <utility>

#include "sim/wire/random_stream.h"

namespace arena {

namespace {

std::vector<std::vector<double>> grid(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<double>> points = {{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& p : points) {
      for (double v : axis.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::vector<std::vector<double>> random_points(const SweepDesign& d,
                                               const std::vector<SweepAxis>& axes) {
  const auto n = static_cast<std::size_t>(d.samples);
  std::vector<std::vector<double>> points(n);
  for (const SweepAxis& axis : axes) {
    sim::wire::RandomStream rng(d.seed, "sweep/random/" + axis.key);
    for (std::vector<double>& p : points) p.push_back(rng.uniform(axis.from, axis.to));
  }
  return points;
}

std::vector<std::vector<double>> latin_hypercube(const SweepDesign& d,
                                                 const std::vector<SweepAxis>& axes) {
  const auto n = static_cast<std::size_t>(d.samples);
  std::vector<std::vector<double>> points(n);
  for (const SweepAxis& axis : axes) {
    sim::wire::RandomStream rng(d.seed, "sweep/latin_hypercube/" + axis.key);
    std::vector<std::size_t> stratum(n);
    std::iota(stratum.begin(), stratum.end(), std::size_t{0});
    for (std::size_t i = n; i > 1; --i) std::swap(stratum[i - 1], stratum[rng.below(i)]);
    const double width = (axis.to - axis.from) / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i)
      points[i].push_back(axis.from + width * (static_cast<double>(stratum[i]) + rng.uniform()));
  }
  return points;
}

}  // namespace

std::string_view to_string(DesignKind kind) {
  switch (kind) {
    case DesignKind::kGrid:
      return "grid";
    case DesignKind::kRandom:
      return "random";
    case DesignKind::kLatinHypercube:
      return "latin_hypercube";
  }
  return "grid";
}

std::optional<DesignKind> design_kind_from(std::string_view name) {
  for (DesignKind k : {DesignKind::kGrid, DesignKind::kRandom, DesignKind::kLatinHypercube})
    if (to_string(k) == name) return k;
  return std::nullopt;
}

std::vector<std::vector<double>> design_points(const SweepDesign& design,
                                               const std::vector<SweepAxis>& axes) {
  switch (design.kind) {
    case DesignKind::kGrid:
      return grid(axes);
    case DesignKind::kRandom:
      return random_points(design, axes);
    case DesignKind::kLatinHypercube:
      return latin_hypercube(design, axes);
  }
  return {};
}

}  // namespace arena

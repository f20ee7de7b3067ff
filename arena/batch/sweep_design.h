// The sample designs of a parameter sweep (`arena sweep`, sweep_spec.h): which values of the
// swept parameters the candidates take.
//
//   grid             every combination of each axis's listed values, the first axis varying
//                    slowest (axis a, value i: the candidates in the order a nested loop gives)
//   random           `samples` points, each axis drawn uniformly from [from, to]
//   latin_hypercube  `samples` points; each axis's range cut into `samples` equal strata, every
//                    stratum used by exactly one point, the pairing of strata across axes and
//                    the place within a stratum drawn at random (McKay, Beckman, Conover 1979)
//
// The random designs draw from sim::wire::RandomStream streams named for the design and the
// axis's key under the spec's design seed, so a design depends only on the spec: the same
// spec gives the same candidates on every machine, and adding an axis does not move the
// others' values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arena {

enum class DesignKind { kGrid, kRandom, kLatinHypercube };

std::string_view to_string(DesignKind kind);
std::optional<DesignKind> design_kind_from(std::string_view name);

struct SweepAxis {
  std::string key;             // a team parameter (team_parameters.h)
  std::vector<double> values;  // grid: the values, in order
  double from = 0.0;           // random and Latin hypercube: the range
  double to = 0.0;
};

struct SweepDesign {
  DesignKind kind = DesignKind::kGrid;
  int samples = 0;  // random and Latin hypercube
  std::uint64_t seed = 1;
};

// One point per candidate, each with one value per axis (in the axes' order).
std::vector<std::vector<double>> design_points(const SweepDesign& design,
                                               const std::vector<SweepAxis>& axes);

}  // namespace arena

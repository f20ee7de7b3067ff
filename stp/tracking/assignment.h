// Optimal assignment of detections to tracks for the opponents (paper, section 2.2.1: opponent
// detections carry no id, so each frame's must be matched to the tracks of the last). The
// Hungarian method (Kuhn 1955, Munkres 1957) in its O(n^3) shortest-augmenting-path form with
// potentials, on a fixed-capacity square cost matrix. It is exact and deterministic: the same
// costs in the same order give the same assignment, ties going to the lower column.
#pragma once

#include <array>

namespace stp::tracking {

inline constexpr int kMaxAssignmentSize = 24;

struct AssignmentProblem {
  int size = 0;  // n: the cost matrix is n x n, n <= kMaxAssignmentSize
  std::array<std::array<double, kMaxAssignmentSize>, kMaxAssignmentSize> cost{};
};

// For each row, its column in a minimum-cost perfect matching.
std::array<int, kMaxAssignmentSize> solve_assignment(const AssignmentProblem& problem);

}  // namespace stp::tracking

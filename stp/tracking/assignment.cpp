// The Hungarian method; see assignment.h. Rows are added one at a time; for each, Dijkstra-like
// relaxation over columns with reduced costs cost - u - v finds the cheapest augmenting path,
// and the potentials are shifted so that reduced costs stay non-negative. Index 0 of `match`
// and `way` is a virtual column that holds the row being added.
#include "stp/tracking/assignment.h"

#include <limits>

namespace stp::tracking {

std::array<int, kMaxAssignmentSize> solve_assignment(const AssignmentProblem& problem) {
  constexpr int kCap = kMaxAssignmentSize + 1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = problem.size;
  std::array<double, kCap> u{};   // row potentials (1-based)
  std::array<double, kCap> v{};   // column potentials (1-based)
  std::array<int, kCap> match{};  // match[column] = row (1-based), 0: free
  std::array<int, kCap> way{};    // previous column on the augmenting path
  const auto cost = [&](int row, int col) { return problem.cost[row - 1][col - 1]; };

  for (int row = 1; row <= n; ++row) {
    match[0] = row;
    int col0 = 0;
    std::array<double, kCap> min_reduced;
    std::array<bool, kCap> used{};
    min_reduced.fill(kInf);
    do {
      used[col0] = true;
      const int row0 = match[col0];
      double delta = kInf;
      int col1 = 0;
      for (int col = 1; col <= n; ++col) {
        if (used[col]) continue;
        const double reduced = cost(row0, col) - u[row0] - v[col];
        if (reduced < min_reduced[col]) {
          min_reduced[col] = reduced;
          way[col] = col0;
        }
        if (min_reduced[col] < delta) {
          delta = min_reduced[col];
          col1 = col;
        }
      }
      for (int col = 0; col <= n; ++col) {
        if (used[col]) {
          u[match[col]] += delta;
          v[col] -= delta;
        } else {
          min_reduced[col] -= delta;
        }
      }
      col0 = col1;
    } while (match[col0] != 0);
    // Flip the augmenting path.
    do {
      const int col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }

  std::array<int, kMaxAssignmentSize> row_to_col;
  row_to_col.fill(-1);
  for (int col = 1; col <= n; ++col) {
    if (match[col] != 0) row_to_col[match[col] - 1] = col - 1;
  }
  return row_to_col;
}

}  // namespace stp::tracking

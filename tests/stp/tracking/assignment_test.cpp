// The Hungarian method (stp/tracking/assignment.cpp): optimal against brute force on random
// problems, and deterministic on ties.
#include "stp/tracking/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "sim/wire/random_stream.h"

namespace stp::tracking {
namespace {

double total(const AssignmentProblem& p, const std::array<int, kMaxAssignmentSize>& rows) {
  double sum = 0.0;
  for (int r = 0; r < p.size; ++r) sum += p.cost[r][rows[static_cast<std::size_t>(r)]];
  return sum;
}

double brute_force(const AssignmentProblem& p) {
  std::array<int, kMaxAssignmentSize> perm{};
  std::iota(perm.begin(), perm.begin() + p.size, 0);
  double best = 1e300;
  do {
    best = std::min(best, total(p, perm));
  } while (std::next_permutation(perm.begin(), perm.begin() + p.size));
  return best;
}

TEST(AssignmentTest, MatchesBruteForceOnRandomProblems) {
  sim::wire::RandomStream stream(7, "assignment-test");
  for (int trial = 0; trial < 200; ++trial) {
    AssignmentProblem p;
    p.size = 1 + static_cast<int>(stream.below(7));
    for (int r = 0; r < p.size; ++r) {
      for (int c = 0; c < p.size; ++c) {
        // Some forbidden pairs, as the opponent tracker builds them.
        p.cost[r][c] = stream.bernoulli(0.2) ? 1e9 : stream.uniform(0.0, 1.0);
      }
    }
    const auto rows = solve_assignment(p);
    std::array<bool, kMaxAssignmentSize> used{};
    for (int r = 0; r < p.size; ++r) {
      const int c = rows[static_cast<std::size_t>(r)];
      ASSERT_GE(c, 0);
      ASSERT_LT(c, p.size);
      ASSERT_FALSE(used[static_cast<std::size_t>(c)]);
      used[static_cast<std::size_t>(c)] = true;
    }
    EXPECT_NEAR(total(p, rows), brute_force(p), 1e-9) << trial;
  }
}

TEST(AssignmentTest, TiesAreBrokenTheSameWayEveryTime) {
  AssignmentProblem p;
  p.size = 3;
  for (auto& row : p.cost) row.fill(1.0);
  const auto first = solve_assignment(p);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(solve_assignment(p), first);
}

TEST(AssignmentTest, EmptyProblemAssignsNothing) {
  const auto rows = solve_assignment(AssignmentProblem{});
  EXPECT_EQ(rows[0], -1);
}

}  // namespace
}  // namespace stp::tracking

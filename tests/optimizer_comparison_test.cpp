#include "compare/optimizer_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ladrc::app {
namespace {

compare::ComparisonRun run_with(const std::string& name, std::vector<std::pair<std::size_t, double>> convergence) {
  compare::ComparisonRun r;
  r.optimizer = name;
  r.convergence = std::move(convergence);
  r.best_cost = r.convergence.back().second;
  r.evaluations = r.convergence.back().first;
  return r;
}

TEST(OptimizerComparison, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(compare::median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(compare::median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_TRUE(std::isnan(compare::median({})));
}

TEST(OptimizerComparison, EvaluationsToReachIsTheFirstIterationAtOrBelowTheTarget) {
  const compare::ComparisonRun r = run_with("pso", {{10, 5.0}, {20, 3.0}, {30, 1.0}});
  EXPECT_EQ(compare::evaluations_to_reach(r, 3.0), 20);
  EXPECT_EQ(compare::evaluations_to_reach(r, 0.5), -1);
  EXPECT_EQ(compare::evaluations_to_reach(r, 9.0), 10);
}

TEST(OptimizerComparison, SummaryCountsRunsThatReachedTheTarget) {
  const std::vector<compare::ComparisonRun> runs = {run_with("a", {{10, 4.0}, {20, 1.0}}),
                                                    run_with("a", {{10, 3.0}, {20, 2.0}}), run_with("b", {{10, 9.0}})};
  const auto stats = compare::summarise(runs, {"a", "b"}, 2.0);
  ASSERT_EQ(stats.size(), 2u);
  EXPECT_EQ(stats[0].runs, 2);
  EXPECT_EQ(stats[0].reached, 2);
  EXPECT_EQ(stats[0].median_evaluations_to_target, 20.0);
  EXPECT_EQ(stats[0].median, 1.5);
  EXPECT_EQ(stats[0].best, 1.0);
  EXPECT_EQ(stats[0].worst, 2.0);
  EXPECT_EQ(stats[1].reached, 0);
  EXPECT_EQ(stats[1].median_evaluations_to_target, -1.0);
}

TEST(OptimizerComparison, MedianConvergenceIsBestSoFarOnAGrid) {
  const std::vector<compare::ComparisonRun> runs = {run_with("a", {{10, 4.0}, {20, 1.0}}),
                                                    run_with("a", {{10, 2.0}, {20, 2.0}}),
                                                    run_with("a", {{15, 3.0}, {20, 0.5}})};
  std::vector<double> grid;
  const auto curves = compare::median_convergence(runs, {"a"}, 20, 2, grid);
  ASSERT_EQ(grid, (std::vector<double>{10.0, 20.0}));
  // At 10 evaluations the third run has no iteration yet (+inf): median of {4, 2, inf}.
  EXPECT_EQ(curves[0][0], 4.0);
  EXPECT_EQ(curves[0][1], 1.0);
}

}  // namespace
}  // namespace ladrc::app

// The tuner's no-regression rule: the penalty is zero for gains no worse than the initial
// ones on every guarded flight, grows with a regression, and the lazy batch application
// leaves the lowest cost of a batch exact while sparing the flights of hopeless candidates.

#include "objectives/regression_guard.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "config/gains_file.hpp"
#include "stage_test_support.hpp"

namespace ladrc::objectives {
namespace {

using control::Loop;

// A yaw stage (psi's three gains) whose flights also serve as the guarded ones.
StageObjective make_yaw_stage(int threads) {
  return testing::stage_over({"paper_attitude_steps", "paper_mass_plus30"}, testing::yaw_gains(), StageConstraints{},
                             threads);
}

RegressionGuard make_guard(const StageObjective& stage, double weight, int threads) {
  std::vector<GuardedFlight> flights;
  const std::vector<double> references = stage.scenario_costs(config::hand_picked_gains().ladrc);
  for (std::size_t s = 0; s < references.size(); ++s)
    flights.push_back({&stage, s, references[s], stage.scenarios()[s].name});
  return RegressionGuard(std::move(flights), weight, threads);
}

TEST(RegressionGuard, RelativeRegressionCountsOnlyWorseCosts) {
  EXPECT_EQ(relative_regression(0.5, 1.0), 0.0);
  EXPECT_EQ(relative_regression(1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(relative_regression(1.25, 1.0), 0.25);
  // A flight flown perfectly by the initial gains: a cost above 1e-9 is a regression, and
  // it stays finite even for the largest finite cost.
  EXPECT_EQ(relative_regression(1e-300, 0.0), 0.0);
  EXPECT_GT(relative_regression(1e-6, 0.0), 0.0);
  EXPECT_TRUE(std::isfinite(relative_regression(std::numeric_limits<double>::max(), 0.0)));
  EXPECT_TRUE(std::isfinite(relative_regression(2e6, 1e-300)));
}

TEST(RegressionGuard, PenaltyIsZeroAtTheReferenceGainsAndGrowsWithARegression) {
  const StageObjective stage = make_yaw_stage(1);
  const RegressionGuard guard = make_guard(stage, 10.0, 1);
  const LadrcGainSet initial = config::hand_picked_gains().ladrc;
  EXPECT_EQ(guard.penalty(initial, 1.0), 0.0);

  // A sluggish yaw loop flies the attitude steps worse than the initial gains.
  const LadrcGainSet sluggish = stage.gains_at(std::vector<double>{60.3, 4.0, 1.0});
  const std::vector<double> costs = guard.flight_costs(sluggish);
  double expected = 0.0;
  for (std::size_t i = 0; i < costs.size(); ++i)
    expected += relative_regression(costs[i], guard.flights()[i].reference);
  ASSERT_GT(expected, 0.0);
  EXPECT_DOUBLE_EQ(guard.penalty(sluggish, 2.0), 10.0 * 2.0 * expected);
}

TEST(RegressionGuard, ZeroWeightSwitchesItOff) {
  const StageObjective stage = make_yaw_stage(1);
  const RegressionGuard guard = make_guard(stage, 0.0, 1);
  EXPECT_FALSE(guard.enabled());
  EXPECT_EQ(guard.penalty(stage.gains_at(std::vector<double>{60.3, 4.0, 1.0}), 1.0), 0.0);
  EXPECT_THROW(RegressionGuard({}, -1.0, 1), std::invalid_argument);
}

TEST(RegressionGuard, BatchLeavesTheLowestCostExactAndHopelessCandidatesAsLowerBounds) {
  const StageObjective stage = make_yaw_stage(1);
  const RegressionGuard guard = make_guard(stage, 10.0, 1);
  // Columns: the initial psi gains, a sluggish psi loop, and the sluggish loop again.
  const LadrcGainSet initial = config::hand_picked_gains().ladrc;
  const auto& psi = initial[control::loop_index(Loop::kPsi)];
  Eigen::MatrixXd points(3, 3);
  points << psi.b0, 60.3, 60.3, psi.w0, 4.0, 4.0, psi.wc, 1.0, 1.0;
  std::vector<double> costs(3);
  stage.evaluate(points, costs);
  const std::vector<double> lower = costs;

  // With a best below the sluggish candidates' stage costs, only the first is guarded.
  const double best = (lower[0] + lower[1]) / 2.0;
  ASSERT_LT(lower[0], best);
  ASSERT_GT(lower[1], best);
  guard.apply_to_batch(stage, points, costs, best, 1.0);
  EXPECT_EQ(costs[0], lower[0]);  // no regression against itself
  EXPECT_EQ(costs[1], lower[1]);  // not flown: a lower bound, above the best
  EXPECT_EQ(costs[2], lower[2]);

  // With no best yet the lowest bound is guarded first; it holds no regression and becomes
  // the best, which the regressing candidates' bounds already miss.
  costs = lower;
  guard.apply_to_batch(stage, points, costs, std::numeric_limits<double>::infinity(), 1.0);
  EXPECT_EQ(costs, lower);

  // Two regressing candidates alone: the first one guarded comes back above the other's
  // bound, so that one is guarded too, and both carry their penalty.
  const Eigen::MatrixXd sluggish_pair = points.rightCols(2);
  std::vector<double> pair{lower[1], lower[2]};
  guard.apply_to_batch(stage, sluggish_pair, pair, std::numeric_limits<double>::infinity(), 1.0);
  const LadrcGainSet sluggish = stage.gains_at(std::vector<double>{60.3, 4.0, 1.0});
  EXPECT_DOUBLE_EQ(pair[0], lower[1] + guard.penalty(sluggish, 1.0));
  EXPECT_DOUBLE_EQ(pair[1], lower[2] + guard.penalty(sluggish, 1.0));
}

TEST(RegressionGuard, BatchResultDoesNotDependOnThreads) {
  const StageObjective one = make_yaw_stage(1), two = make_yaw_stage(2);
  const RegressionGuard guard_one = make_guard(one, 10.0, 1), guard_two = make_guard(two, 10.0, 2);
  Eigen::MatrixXd points(3, 4);
  points << 60.3, 40.0, 80.0, 20.0, 10.0, 4.0, 30.0, 8.0, 6.0, 1.0, 12.0, 3.0;
  std::vector<double> a(4), b(4);
  one.evaluate(points, a);
  two.evaluate(points, b);
  guard_one.apply_to_batch(one, points, a, std::numeric_limits<double>::infinity(), 1.0);
  guard_two.apply_to_batch(two, points, b, std::numeric_limits<double>::infinity(), 1.0);
  for (int j = 0; j < 4; ++j) EXPECT_EQ(a[j], b[j]) << j;
}

}  // namespace
}  // namespace ladrc::objectives

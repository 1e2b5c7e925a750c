// CountedObjective: the budget, non-finite costs, the unit box and the best point.

#include "optimizer/counted_objective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ladrc::optimizer {
namespace {

TEST(CountedObjective, TruncatesTheBatchWhenTheBudgetRunsOut) {
  std::size_t calls = 0;
  const Problem problem(BoxScaling({0.0}, {1.0}), [&](const Eigen::MatrixXd& p, std::span<double> c) {
    calls += std::size_t(p.cols());
    for (double& v : c) v = 1.0;
  });
  CountedObjective objective(problem, 10);
  std::vector<double> costs(7);
  EXPECT_EQ(objective.evaluate(Eigen::MatrixXd::Constant(1, 7, 0.5), costs), 7u);
  EXPECT_EQ(objective.evaluate(Eigen::MatrixXd::Constant(1, 7, 0.5), costs), 3u);
  EXPECT_EQ(objective.evaluate(Eigen::MatrixXd::Constant(1, 7, 0.5), costs), 0u);
  EXPECT_EQ(calls, 10u);
  EXPECT_EQ(objective.evaluations(), 10u);
  EXPECT_TRUE(objective.exhausted());
}

TEST(CountedObjective, ReplacesNonFiniteCostsByPenaltyWhenObjectiveReturnsThem) {
  const Problem problem(BoxScaling({0.0}, {1.0}), [](const Eigen::MatrixXd&, std::span<double> c) {
    c[0] = std::numeric_limits<double>::quiet_NaN();
    c[1] = std::numeric_limits<double>::infinity();
    c[2] = -std::numeric_limits<double>::infinity();
    c[3] = 2.0;
  });
  CountedObjective objective(problem, 0);
  std::vector<double> costs(4);
  objective.evaluate(Eigen::MatrixXd::Constant(1, 4, 0.5), costs);
  EXPECT_EQ(costs[0], kNonFinitePenalty);
  EXPECT_EQ(costs[1], kNonFinitePenalty);
  EXPECT_EQ(costs[2], kNonFinitePenalty);  // -inf is not a "very good" cost, it is a broken one
  EXPECT_EQ(costs[3], 2.0);
  EXPECT_EQ(objective.best_cost(), 2.0);
}

TEST(CountedObjective, RejectsPointsOutsideTheUnitBoxWhenAnAlgorithmProducesThem) {
  bool called = false;
  const Problem problem(BoxScaling({0.0}, {1.0}), [&](const Eigen::MatrixXd&, std::span<double>) { called = true; });
  CountedObjective objective(problem, 0);
  double cost = 0.0;
  EXPECT_THROW(objective.evaluate_one(Eigen::VectorXd::Constant(1, 1.0 + 1e-15), cost), std::logic_error);
  EXPECT_THROW(objective.evaluate_one(Eigen::VectorXd::Constant(1, std::nan("")), cost), std::logic_error);
  EXPECT_FALSE(called);
  EXPECT_EQ(objective.evaluations(), 0u);
}

TEST(CountedObjective, ReportsBestPointInUserCoordinatesWhenBoxIsLog) {
  const Problem problem(BoxScaling({1.0}, {100.0}, {Scaling::kLog}), [](const Eigen::MatrixXd& p, std::span<double> c) {
    for (Eigen::Index j = 0; j < p.cols(); ++j) c[std::size_t(j)] = std::abs(p(0, j) - 10.0);
  });
  CountedObjective objective(problem, 0);
  std::vector<double> costs(3);
  Eigen::MatrixXd u(1, 3);
  u << 0.0, 0.5, 1.0;
  objective.evaluate(u, costs);
  ASSERT_EQ(objective.best_user().size(), 1u);
  EXPECT_NEAR(objective.best_user()[0], 10.0, 1e-12);
}

}  // namespace
}  // namespace ladrc::optimizer

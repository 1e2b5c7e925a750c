// Batch evaluators and CountedObjective: parallel evaluation, exceptions out of OpenMP,
// budget truncation, non-finite costs and the box check.

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "optimizer/batch_evaluator.hpp"
#include "optimizer/counted_objective.hpp"

namespace ladrc::optimizer {
namespace {

double weighted_sum(std::span<const double> x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += double(i + 1) * x[i];
  return s;
}

Eigen::MatrixXd grid(Eigen::Index d, Eigen::Index n) {
  Eigen::MatrixXd p(d, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < d; ++i) p(i, j) = double((7 * j + 3 * i) % 11) / 10.0;
  return p;
}

TEST(OpenMpEvaluator, MatchesSerialBitForBitWhenThreadCountVaries) {
  const Eigen::MatrixXd points = grid(4, 257);
  std::vector<double> serial(257), one(257), two(257);
  SerialEvaluator().evaluate(weighted_sum, points, serial);
  OpenMpEvaluator(1).evaluate(weighted_sum, points, one);
  OpenMpEvaluator(2).evaluate(weighted_sum, points, two);
  EXPECT_EQ(serial, one);
  EXPECT_EQ(serial, two);
}

TEST(OpenMpEvaluator, RethrowsLowestIndexFailureAfterTheRegionWhenPointsThrow) {
  const Eigen::MatrixXd points = grid(2, 64);
  std::atomic<int> calls{0};
  PointObjective f = [&](std::span<const double> x) -> double {
    ++calls;
    if (x[1] > 0.75) throw std::runtime_error("bad point " + std::to_string(x[1]));
    return 0.0;
  };
  std::vector<double> costs(64);
  try {
    OpenMpEvaluator(2).evaluate(f, points, costs);
    FAIL() << "expected the objective's exception";
  } catch (const std::runtime_error& e) {
    // Column 0 has x[1] = 0 (fine); the lowest failing column is the first with x[1] > 0.75.
    Eigen::Index first = -1;
    for (Eigen::Index j = 0; j < points.cols() && first < 0; ++j)
      if (points(1, j) > 0.75) first = j;
    EXPECT_EQ(std::string(e.what()), "bad point " + std::to_string(points(1, first)));
  }
  EXPECT_EQ(calls.load(), 64);  // every point was still attempted: no early exit from the loop
}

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

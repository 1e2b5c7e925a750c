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

}  // namespace
}  // namespace ladrc::optimizer

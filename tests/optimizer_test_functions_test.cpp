// Standard test functions: values at known points, and the shift.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "optimizer/test_functions.hpp"

namespace ladrc::optimizer {
namespace {

const TestFunction kAll[] = {TestFunction::kSphere, TestFunction::kRosenbrock, TestFunction::kRastrigin,
                             TestFunction::kAckley, TestFunction::kGriewank};

TEST(TestProblem, IsZeroAtItsMinimizerWhenShiftedOrNot) {
  for (TestFunction f : kAll) {
    for (auto shift : {std::optional<std::uint64_t>{}, std::optional<std::uint64_t>{9}}) {
      const TestProblem p(f, 7, shift);
      EXPECT_NEAR(p(p.minimizer()), 0.0, 1e-12) << p.name();
      std::vector<double> off = p.minimizer();
      off[3] += 0.3;
      EXPECT_GT(p(off), 0.0) << p.name();
    }
  }
}

TEST(TestProblem, MatchesClosedFormValuesWhenUnshifted) {
  const std::vector<double> ones(4, 1.0), zeros(4, 0.0);
  EXPECT_DOUBLE_EQ(TestProblem(TestFunction::kSphere, 4)(ones), 4.0);
  EXPECT_DOUBLE_EQ(TestProblem(TestFunction::kRosenbrock, 4)(zeros), 3.0);  // (d-1) (1-0)^2
  EXPECT_NEAR(TestProblem(TestFunction::kRastrigin, 4)(ones), 4.0, 1e-12);  // cos(2 pi) = 1
  // Ackley at z = 1: sqrt(mean z^2) = 1 and mean cos(2 pi z) = 1, so 20 - 20 e^-0.2.
  EXPECT_NEAR(TestProblem(TestFunction::kAckley, 4)(ones), 20.0 - 20.0 * std::exp(-0.2), 1e-12);
  EXPECT_NEAR(TestProblem(TestFunction::kGriewank, 1)(std::vector<double>{std::numbers::pi}),
              1.0 + std::numbers::pi * std::numbers::pi / 4000.0 + 1.0, 1e-12);
}

TEST(TestProblem, PutsShiftedMinimizerInCentralHalfOfBoxWhenShifted) {
  for (TestFunction f : kAll) {
    const TestProblem p(f, 50, 123);
    const double w = p.upper() - p.lower();
    for (double m : p.minimizer()) {
      EXPECT_GE(m, p.lower() + 0.25 * w);
      EXPECT_LE(m, p.upper() - 0.25 * w);
    }
    EXPECT_NE(p.minimizer(), TestProblem(f, 50, 124).minimizer());
    EXPECT_EQ(p.minimizer(), TestProblem(f, 50, 123).minimizer());
  }
}

TEST(TestProblem, ThrowsWhenDimensionIsTooSmall) {
  EXPECT_THROW(TestProblem(TestFunction::kSphere, 0), std::invalid_argument);
  EXPECT_THROW(TestProblem(TestFunction::kRosenbrock, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ladrc::optimizer

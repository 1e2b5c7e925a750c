// The y axis of compare's convergence plot: linear over the final span when the methods end
// close, logarithmic when costs converge by decades.

#include "compare/convergence_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

TEST(ConvergenceAxis, CloseFinalCostsAfterAWideStartGetALinearAxisOverTheFinalSpan) {
  // A tuning stage: the first candidates cost 100x the final ones, which end within 3 %.
  const std::vector<std::vector<double>> curves = {
      {NAN, 400.0, 5.0, 4.40}, {NAN, 90.0, 4.8, 4.32}, {500.0, 6.0, 4.5, 4.45}};
  const std::string axis = ladrc::compare::convergence_y_axis(curves);
  EXPECT_EQ(axis.find("logscale"), std::string::npos) << axis;
  // From just below the lowest cost (4.32) to 4.32 + 8 x (4.40 - 4.32) = 4.96.
  EXPECT_NE(axis.find(":4.96]"), std::string::npos) << axis;
}

TEST(ConvergenceAxis, CostsConvergingByDecadesGetALogarithmicAxis) {
  const std::vector<std::vector<double>> curves = {{10.0, 1e-3, 1e-9}, {12.0, 1.0, 0.5}, {9.0, 2.0, 1.0}};
  EXPECT_NE(ladrc::compare::convergence_y_axis(curves).find("set logscale y"), std::string::npos);
}

TEST(ConvergenceAxis, NarrowCurvesGetALinearAxisOverTheirSpan) {
  const std::string axis = ladrc::compare::convergence_y_axis({{2.0, 1.5, 1.0}, {1.8, 1.2}});
  EXPECT_EQ(axis.find("logscale"), std::string::npos) << axis;
  EXPECT_NE(axis.find("[0.95:2.05]"), std::string::npos) << axis;
}

}  // namespace

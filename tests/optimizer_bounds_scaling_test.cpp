// BoxScaling: the map between the user's box and the unit box the algorithms work in.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "optimizer/bounds_scaling.hpp"
#include "optimizer/random_stream.hpp"

namespace ladrc::optimizer {
namespace {

TEST(BoxScaling, MapsCornersAndMidpointLinearlyWhenLinear) {
  const BoxScaling box({-5.0, 0.0}, {10.0, 2.0});
  const Eigen::Vector2d lo = box.to_user(Eigen::Vector2d(0.0, 0.0));
  const Eigen::Vector2d hi = box.to_user(Eigen::Vector2d(1.0, 1.0));
  const Eigen::Vector2d mid = box.to_user(Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(lo[0], -5.0);
  EXPECT_EQ(hi[0], 10.0);
  EXPECT_EQ(hi[1], 2.0);
  EXPECT_DOUBLE_EQ(mid[0], 2.5);
  EXPECT_DOUBLE_EQ(mid[1], 0.5);
}

TEST(BoxScaling, MapsMidpointToGeometricMeanWhenLog) {
  const BoxScaling box({0.1}, {1000.0}, {Scaling::kLog});
  // u = 1/4 is one decade of four above 0.1, u = 1/2 is sqrt(0.1 * 1000) = 10.
  EXPECT_NEAR(box.to_user(Eigen::VectorXd::Constant(1, 0.25))[0], 1.0, 1e-12);
  EXPECT_NEAR(box.to_user(Eigen::VectorXd::Constant(1, 0.5))[0], 10.0, 1e-12);
}

TEST(BoxScaling, RoundTripsPointsWhenMixedScaling) {
  const BoxScaling box({-1.0, 0.01, 2.0}, {1.0, 100.0, 3.0}, {Scaling::kLinear, Scaling::kLog, Scaling::kLinear});
  const Eigen::Vector3d user(0.3, 4.2, 2.9);
  const Eigen::VectorXd back = box.to_user(box.to_unit(user));
  EXPECT_NEAR((back - user).norm(), 0.0, 1e-13);
}

TEST(BoxScaling, StaysInsideBoxWhenUnitCoordinatesAreAtOrBeyondWalls) {
  // exp(log(hi)) may round above hi; 1e4 random log boxes check the clamp holds.
  RandomStream rng(7, 0, 0, StreamPurpose::kProblemShift);
  for (int k = 0; k < 10000; ++k) {
    const double lo = std::exp(rng.uniform(-20.0, 5.0));
    const double hi = lo * std::exp(rng.uniform(0.01, 20.0));
    const BoxScaling box({lo}, {hi}, {Scaling::kLog});
    for (double u : {0.0, 1.0, -0.5, 1.5}) {
      const double x = box.to_user(Eigen::VectorXd::Constant(1, u))[0];
      ASSERT_GE(x, lo);
      ASSERT_LE(x, hi);
    }
  }
}

TEST(BoxScaling, ThrowsWithDimensionWhenBoundsAreInvalid) {
  EXPECT_THROW(BoxScaling({0.0, 1.0}, {1.0, 1.0}), std::invalid_argument);         // lower == upper
  EXPECT_THROW(BoxScaling({0.0}, {1.0}, {Scaling::kLog}), std::invalid_argument);  // log with lower 0
  EXPECT_THROW(BoxScaling({0.0}, {INFINITY}), std::invalid_argument);
  EXPECT_THROW(BoxScaling({}, {}), std::invalid_argument);
  try {
    BoxScaling({0.0, 2.0}, {1.0, 1.0});
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dimension 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ladrc::optimizer

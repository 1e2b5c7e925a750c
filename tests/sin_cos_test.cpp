// control/sin_cos.hpp against long double sinl/cosl (x87 extended precision, 11 more bits than
// double): the stated error bounds, the zeros of sin and cos, the fallback beyond the kernel's
// range and non-finite input (the lane form: tests/lanes_test.cpp).

#include "control/sin_cos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

namespace ladrc::control {
namespace {

// |got - exact| in units in the last place of the exact value rounded to double.
double ulps(double got, long double exact) {
  const double rounded = static_cast<double>(exact);
  const double a = std::abs(rounded);
  const double ulp = a == 0.0 ? std::numeric_limits<double>::denorm_min()
                              : std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / ulp);
}

double worst_ulps(double range, int samples) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-range, range);
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double x = angle(random);
    const SinCos v = sin_cos(x);
    worst = std::max({worst, ulps(v.sin, sinl(x)), ulps(v.cos, cosl(x))});
  }
  return worst;
}

TEST(SinCos, WithinOneAndAHalfUlpUpToAHundredRadians) {
  EXPECT_LE(worst_ulps(1.0, 200000), 1.1);
  EXPECT_LE(worst_ulps(100.0, 200000), 1.5);
}

TEST(SinCos, WithinTwoAndAHalfUlpUpToTheReductionLimit) { EXPECT_LE(worst_ulps(kSinCosReduceLimit, 200000), 2.5); }

TEST(SinCos, KeepsRelativeAccuracyNextToTheZeros) {
  // The doubles nearest k pi/2 and their neighbours: there one of sin, cos is tiny and a
  // reduction that loses digits shows as a large relative error.
  double worst = 0.0;
  for (long k = -2000; k <= 2000; ++k) {
    double x = static_cast<double>(static_cast<long double>(k) * 1.5707963267948966192313216916397514L);
    for (int j = 0; j < 8; ++j) x = std::nextafter(x, -INFINITY);
    for (int j = 0; j < 16; ++j, x = std::nextafter(x, INFINITY)) {
      const SinCos v = sin_cos(x);
      worst = std::max({worst, ulps(v.sin, sinl(x)), ulps(v.cos, cosl(x))});
    }
  }
  EXPECT_LE(worst, 1.0);
}

TEST(SinCos, SmallAnglesGiveTheAngleAndOne) {
  for (double x : {0.0, 1e-300, -1e-200, 1e-9, -2e-9}) {
    const SinCos v = sin_cos(x);
    EXPECT_EQ(v.sin, x);
    EXPECT_EQ(v.cos, 1.0);
  }
  // sin(-0) comes out as +0 (r + r u S(u) adds +0): no sign of zero is promised.
}

TEST(SinCos, BeyondTheLimitAndNonFiniteFallBackToTheLibrary) {
  for (double x : {2e6, -1e12, 1e300}) {
    EXPECT_EQ(sin_cos(x).sin, std::sin(x));
    EXPECT_EQ(sin_cos(x).cos, std::cos(x));
  }
  for (double x : {INFINITY, -INFINITY, NAN}) {
    EXPECT_TRUE(std::isnan(sin_cos(x).sin));
    EXPECT_TRUE(std::isnan(sin_cos(x).cos));
  }
}

}  // namespace
}  // namespace ladrc::control

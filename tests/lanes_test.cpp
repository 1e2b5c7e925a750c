// simulation/lanes.hpp: every lane operation gives per lane the bits of the scalar operation
// the laws are written with (control/scalar_ops.hpp, control/sin_cos.hpp), NaN and the
// kernel's out-of-range fallback included -- what lets one template text serve both.

#include "simulation/lanes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "control/scalar_ops.hpp"

namespace ladrc::simulation::lanes {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Eight values with the awkward ones in: NaN, infinities, signed zeros, equal bounds.
Lanes awkward(double shift) {
  const double inf = std::numeric_limits<double>::infinity();
  const double values[kLanes] = {-1.5 + shift, 0.25, std::nan(""), inf, -inf, -0.0, 3.0 - shift, 1.0};
  return Lanes::load(values);
}

TEST(Lanes, SinCosEqualsTheScalarCallBitForBit) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  for (int round = 0; round < 1000; ++round) {
    double x[kLanes];
    for (double& v : x) v = angle(random);
    if (round % 10 == 0) x[round % 8] = round % 20 == 0 ? 3e7 : NAN;  // one lane out of range
    const control::SinCosOf<Lanes> v = sin_cos_of(Lanes::load(x));
    for (int l = 0; l < kLanes; ++l) {
      const control::SinCos s = control::sin_cos(x[l]);
      EXPECT_TRUE(same_bits(v.sin[l], s.sin)) << x[l];
      EXPECT_TRUE(same_bits(v.cos[l], s.cos)) << x[l];
    }
  }
}

TEST(Lanes, SelectClampMinMaxMatchTheScalarOpsPerLane) {
  const Lanes a = awkward(0.0), b = awkward(2.0), lo = Lanes(-1.0), hi = Lanes(2.0);
  const Lanes c = clamp(a, lo, hi), mx = max(a, b), mn = min(a, b);
  const Lanes s = select(a < b, a, b);
  for (int l = 0; l < kLanes; ++l) {
    EXPECT_TRUE(same_bits(c[l], control::clamp(a[l], -1.0, 2.0))) << l;
    EXPECT_TRUE(same_bits(mx[l], control::max(a[l], b[l]))) << l;
    EXPECT_TRUE(same_bits(mn[l], control::min(a[l], b[l]))) << l;
    EXPECT_TRUE(same_bits(s[l], control::select(a[l] < b[l], a[l], b[l]))) << l;
    EXPECT_EQ(is_finite(a)[l], control::is_finite(a[l])) << l;
  }
}

TEST(Lanes, ArithmeticWithScalarsEqualsThePerLaneArithmetic) {
  const Lanes a = awkward(0.5), b = awkward(-0.75);
  const Lanes r = (a + b) * 0.5 - 3.0 / b + -a;
  for (int l = 0; l < kLanes; ++l) {
    EXPECT_TRUE(same_bits(r[l], (a[l] + b[l]) * 0.5 - 3.0 / b[l] + -a[l])) << l;
  }
  const Mask m = (a >= b) | !(a == a);
  for (int l = 0; l < kLanes; ++l) EXPECT_EQ(m[l], (a[l] >= b[l]) || !(a[l] == a[l])) << l;
}

}  // namespace
}  // namespace ladrc::simulation::lanes

// LADRC = ESO + Gao's law: the closed loop on an exact integrator plant behaves like the
// (s + wc)^n design, rejects an unknown constant disturbance, respects its clamp, refuses
// non-finite input and compiles for float.

#include "control/ladrc.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ladrc::control {
namespace {

// Exact ZOH sampling of y^(n) = f + b u (f constant), u held over each period.
struct Integrator {
  int order;
  double b;
  double ts;
  double y = 0.0, dy = 0.0;
  void step(double u, double f = 0.0) {
    const double a = f + b * u;
    if (order == 1) {
      y += ts * a;
    } else {
      y += ts * dy + 0.5 * ts * ts * a;
      dy += ts * a;
    }
  }
};

// Largest deviation over [0, duration] of the sampled closed-loop step response from the
// continuous design response `ideal(t)`, for a unit step at t = 0.
template <int Order, class Ideal>
double worst_deviation(double wc, double w0, double ts, double duration, double f, Ideal ideal,
                       double* final_value = nullptr) {
  const double b = 25.0;
  Ladrc<double, Order> ctrl;
  EXPECT_TRUE(ctrl.configure({b, w0, wc}, ts, -1e9, 1e9));
  Integrator plant{Order, b, ts};
  auto s = ctrl.initial_state(0.0, 0.0, 0.0);
  double worst = 0.0;
  const int steps = static_cast<int>(duration / ts);
  for (int k = 0; k <= steps; ++k) {
    worst = std::max(worst, std::abs(plant.y - ideal(k * ts)));
    plant.step(ctrl.step(s, plant.y, 1.0), f);
  }
  if (final_value) *final_value = plant.y;
  return worst;
}

TEST(Ladrc, FirstOrderStepResponseMatchesOneMinusExpMinusWcT) {
  const double wc = 5.0;
  const auto ideal = [&](double t) { return 1.0 - std::exp(-wc * t); };
  // No disturbance: only the sampling differs from the design, O(wc Ts) = 0.5 %.
  EXPECT_LT(worst_deviation<1>(wc, 10 * wc, 0.001, 3.0, 0.0, ideal), 0.005);
}

TEST(Ladrc, SecondOrderStepResponseMatchesCriticallyDampedDesign) {
  const double wc = 5.0;
  const auto ideal = [&](double t) { return 1.0 - std::exp(-wc * t) * (1.0 + wc * t); };
  EXPECT_LT(worst_deviation<2>(wc, 10 * wc, 0.001, 3.0, 0.0, ideal), 0.005);
}

// The continuous LADRC(n = 2) loop (plant y'' = f + b u, ESO (3.2) with (3.4), Gao's law)
// integrated by RK4 at 10 us: an independent reference for the discrete code. Returns y
// every 10 ms from t = 0, kSamples values.
constexpr int kSamples = 301;
std::array<double, kSamples> continuous_second_order(double wc, double w0, double f) {
  const double l1 = 3 * w0, l2 = 3 * w0 * w0, l3 = w0 * w0 * w0, r = 1.0;
  // x = (y, y', z1, z2, z3); with b0 = b the gain cancels, so integrate v = b u directly.
  using V = std::array<double, 5>;
  const auto deriv = [&](const V& x) {
    const double v = wc * wc * (r - x[2]) - 2 * wc * x[3] - x[4];
    const double e = x[0] - x[2];
    return V{x[1], f + v, x[3] + l1 * e, x[4] + v + l2 * e, l3 * e};
  };
  std::array<double, kSamples> out{};
  V x{};
  const double h = 1e-5;
  for (int i = 0; i < kSamples; ++i) {
    out[i] = x[0];
    for (int k = 0; k < 1000; ++k) {
      const V k1 = deriv(x);
      V tmp;
      for (int j = 0; j < 5; ++j) tmp[j] = x[j] + 0.5 * h * k1[j];
      const V k2 = deriv(tmp);
      for (int j = 0; j < 5; ++j) tmp[j] = x[j] + 0.5 * h * k2[j];
      const V k3 = deriv(tmp);
      for (int j = 0; j < 5; ++j) tmp[j] = x[j] + h * k3[j];
      const V k4 = deriv(tmp);
      for (int j = 0; j < 5; ++j) x[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  return out;
}

TEST(Ladrc, FirstOrderDisturbanceResponseMatchesContinuousDesign) {
  // Unknown f = 2.5 (acceleration units) from t = 0 against a unit step. Continuous LADRC
  // (n = 1): Y = R wc/(s + wc) + f (s + 2 w0 + wc) / ((s + wc)(s + w0)^2), whose inverse is
  //   y(t) = 1 - e^{-wc t} + f [A (e^{-wc t} - e^{-w0 t}) + C t e^{-w0 t}],
  //   A = 2 w0 / (w0 - wc)^2,  C = (w0 + wc) / (wc - w0).
  const double wc = 5.0, w0 = 50.0, f = 2.5, ts = 0.001;
  const double a = 2 * w0 / ((w0 - wc) * (w0 - wc)), c = (w0 + wc) / (wc - w0);
  const auto design = [&](double t) {
    return 1.0 - std::exp(-wc * t) + f * (a * (std::exp(-wc * t) - std::exp(-w0 * t)) + c * t * std::exp(-w0 * t));
  };
  double final_value = 0.0;
  // The disturbance alone moves y by up to 0.077; sampling at w0 Ts = 0.05 shifts that by a
  // few percent of itself, hence 0.5 % of the step.
  EXPECT_LT(worst_deviation<1>(wc, w0, ts, 5.0, f, design, &final_value), 0.005);
  EXPECT_NEAR(final_value, 1.0, 1e-6);  // no offset: the ESO integrates f away
  // Without the disturbance term the design would be off by far more than the tolerance.
  const auto no_disturbance = [&](double t) { return 1.0 - std::exp(-wc * t); };
  EXPECT_GT(worst_deviation<1>(wc, w0, ts, 5.0, f, no_disturbance), 0.05);
}

TEST(Ladrc, SecondOrderDisturbanceResponseMatchesContinuousDesign) {
  const double wc = 5.0, w0 = 50.0, f = 2.5, ts = 0.001;
  const std::array<double, kSamples> ref = continuous_second_order(wc, w0, f);
  const double b = 25.0;
  Ladrc<double, 2> ctrl;
  ASSERT_TRUE(ctrl.configure({b, w0, wc}, ts, -1e9, 1e9));
  Integrator plant{2, b, ts};
  auto s = ctrl.initial_state(0.0, 0.0, 0.0);
  double worst = 0.0, peak_disturbance = 0.0;
  for (int k = 0; k < 10 * kSamples; ++k) {
    if (k % 10 == 0) {  // compare at the 10 ms marks of the reference
      const double t = k * ts, want = ref[k / 10];
      worst = std::max(worst, std::abs(plant.y - want));
      peak_disturbance = std::max(peak_disturbance, std::abs(want - (1.0 - std::exp(-wc * t) * (1.0 + wc * t))));
    }
    plant.step(ctrl.step(s, plant.y, 1.0), f);
  }
  std::printf("n=2 disturbance: worst deviation from continuous %.5f, disturbance peak %.4f\n", worst,
              peak_disturbance);
  EXPECT_LT(worst, 0.005);
  EXPECT_GT(peak_disturbance, 0.01);  // the disturbance visibly moves y: the check has teeth
  for (int k = 0; k < 2000; ++k) plant.step(ctrl.step(s, plant.y, 1.0), f);
  EXPECT_NEAR(plant.y, 1.0, 1e-6);
  EXPECT_NEAR(s.z[2], f, 1e-6);
}

TEST(Ladrc, OutputStaysInsideClampAndObserverSeesClampedInput) {
  const double b = 10.0, ts = 0.01, u_max = 0.5;
  Ladrc<double, 2> ctrl;
  ASSERT_TRUE(ctrl.configure({b, 60.0, 6.0}, ts, -u_max, u_max));
  Integrator plant{2, b, ts};
  auto s = ctrl.initial_state(0.0, 0.0, 0.0);
  int saturated = 0;
  double worst_estimate = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double u = ctrl.step(s, plant.y, 10.0);
    EXPECT_LE(std::abs(u), u_max);
    EXPECT_EQ(s.u_prev, u);  // what the observer will see next period
    if (std::abs(u) == u_max) ++saturated;
    plant.step(u);
    worst_estimate = std::max(worst_estimate, std::abs(s.z[2]));
  }
  EXPECT_GT(saturated, 100);  // a long saturated climb (the limit gives 5 m/s^2 at most)
  // Fed the clamped input, the observer never mistakes the missing acceleration for a
  // disturbance (had it seen the unclamped u, z3 would reach b (u - u_max), hundreds here):
  // the true f is 0 and the plant is exact, so z3 stays at rounding level.
  EXPECT_LT(worst_estimate, 1e-9);
  EXPECT_NEAR(plant.y, 10.0, 1e-3);
}

TEST(Ladrc, NonFiniteMeasurementOrReferenceIsRefusedAndStateKept) {
  Ladrc<double, 2> ctrl;
  ASSERT_TRUE(ctrl.configure({2.0, 50.0, 5.0}, 0.01, -10.0, 10.0));
  auto s = ctrl.initial_state(0.1, 0.0, 0.0);
  const double u0 = ctrl.step(s, 0.1, 1.0);
  const auto before = s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ctrl.step(s, nan, 1.0), u0);
  EXPECT_EQ(ctrl.step(s, 0.1, inf), u0);
  EXPECT_EQ(ctrl.step(s, -inf, nan), u0);
  EXPECT_EQ(s.z, before.z);
  EXPECT_EQ(s.u_prev, before.u_prev);
  EXPECT_EQ(s.y_prev, before.y_prev);
  // and the next finite sample carries on as if nothing had happened
  auto reference = before;
  EXPECT_EQ(ctrl.step(s, 0.1, 1.0), ctrl.step(reference, 0.1, 1.0));
}

TEST(Ladrc, ConfigureRejectsInvalidGainsAndKeepsPreviousConfiguration) {
  Ladrc<double, 1> ctrl;
  const double ts = 0.01;
  ASSERT_TRUE(ctrl.configure({1.0, 10.0, 1.0}, ts, -1.0, 1.0));
  const auto s0 = ctrl.initial_state(0.0, 0.0, 0.0);
  auto s = s0;
  const double u_good = ctrl.step(s, 0.0, 1.0);
  for (const LadrcGains<double> bad :
       {LadrcGains<double>{0.0, 10.0, 1.0}, LadrcGains<double>{1.0, -10.0, 1.0}, LadrcGains<double>{1.0, 10.0, 0.0},
        LadrcGains<double>{NAN, 10.0, 1.0}, LadrcGains<double>{1.0, INFINITY, 1.0}}) {
    EXPECT_FALSE(ctrl.configure(bad, ts, -1.0, 1.0));
  }
  EXPECT_FALSE(ctrl.configure({1.0, 10.0, 1.0}, 0.0, -1.0, 1.0));
  EXPECT_FALSE(ctrl.configure({1.0, 10.0, 1.0}, ts, 1.0, -1.0));
  EXPECT_FALSE(ctrl.configure({1.0, 10.0, 1.0}, ts, NAN, 1.0));
  s = s0;
  EXPECT_EQ(ctrl.step(s, 0.0, 1.0), u_good);
  // An unconfigured controller never moves its output.
  Ladrc<double, 1> blank;
  auto sb = blank.initial_state(0.0, 0.0, 0.0);
  EXPECT_EQ(blank.step(sb, 5.0, 1.0), 0.0);
}

TEST(Ladrc, FloatInstantiationTracksTheDoubleOne) {
  const float b = 25.0f, ts = 0.002f;
  Ladrc<float, 2> cf;
  Ladrc<double, 2> cd;
  ASSERT_TRUE(cf.configure({b, 80.0f, 8.0f}, ts, -100.0f, 100.0f));
  ASSERT_TRUE(cd.configure({b, 80.0, 8.0}, ts, -100.0, 100.0));
  auto sf = cf.initial_state(0.0f, 0.0f, 0.0f);
  auto sd = cd.initial_state(0.0, 0.0, 0.0);
  Integrator pf{2, b, ts}, pd{2, b, ts};
  double worst = 0.0;
  for (int k = 0; k < 1500; ++k) {
    pf.step(cf.step(sf, static_cast<float>(pf.y), 1.0f));
    pd.step(cd.step(sd, pd.y, 1.0));
    worst = std::max(worst, std::abs(pf.y - pd.y));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(pf.y, 1.0, 1e-3);
}

}  // namespace
}  // namespace ladrc::control

// The total disturbance Fig. 9(c) compares the yaw ESO with: the true one read off a trace,
// and an exact observer's view of it, on series whose answers are known analytically.

#include "report/report_total_disturbance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace ladrc::report;

TEST(ReportTrueDisturbance, ConstantAccelerationMinusB0TimesCommand) {
  // dpsi = a t exactly, u constant: f = a - b0 u in every period but the last.
  const double ts = 0.01, a = 2.5, b0 = 60.0, u = 0.01;
  std::vector<double> rate(50), command(50, u);
  for (int k = 0; k < 50; ++k) rate[k] = a * k * ts;
  const std::vector<double> f = true_total_disturbance(rate, command, b0, ts);
  for (int k = 0; k < 49; ++k) EXPECT_NEAR(f[k], a - b0 * u, 1e-9) << k;
  EXPECT_TRUE(std::isnan(f.back()));
}

TEST(ReportTrueDisturbance, ObserverViewHasUnitGainAndThreeLagsOfBeta) {
  const double w0 = 10.0, ts = 0.01, beta = std::exp(-w0 * ts);
  EXPECT_NEAR(observer_view(std::vector<double>(20, 3.0), w0, ts).back(), 3.0, 1e-12);
  // A unit step entering at k = 1 (seen at k = 2): the third lag's response after n inputs
  // is 1 - beta^n (1 + n (1 - beta) + n (n + 1) / 2 (1 - beta)^2).
  std::vector<double> step(200, 1.0);
  step[0] = 0.0;
  const std::vector<double> v = observer_view(step, w0, ts);
  for (int k : {5, 20, 100}) {
    const double n = k - 1;
    const double q = 1.0 - beta;
    const double expected = 1.0 - std::pow(beta, n) * (1.0 + n * q + n * (n + 1) / 2.0 * q * q);
    EXPECT_NEAR(v[k], expected, 1e-9) << k;
  }
}

}  // namespace

// The discrete extended state observer: pole placement of both discretisations, disturbance
// tracking on exactly sampled plants, and where each discretisation loses stability.

#include "control/eso.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <vector>

#include "control/ladrc.hpp"

namespace ladrc::control {
namespace {

template <int Order>
using MatrixN = Eigen::Matrix<double, Order + 1, Order + 1>;

template <int Order>
MatrixN<Order> to_eigen(const typename Eso<double, Order>::Matrix& m) {
  MatrixN<Order> out;
  for (int i = 0; i <= Order; ++i)
    for (int j = 0; j <= Order; ++j) out(i, j) = m[i][j];
  return out;
}

// Characteristic polynomial det(lambda I - M) = lambda^N + c[1] lambda^(N-1) + ... + c[N],
// from the traces of powers (Newton's identities): independent of any eigen-solver and well
// conditioned even when all roots coincide.
template <int N>
std::vector<double> char_poly(const Eigen::Matrix<double, N, N>& m) {
  std::vector<double> c(N + 1, 0.0), p(N + 1, 0.0);
  c[0] = 1.0;
  Eigen::Matrix<double, N, N> power = Eigen::Matrix<double, N, N>::Identity();
  for (int k = 1; k <= N; ++k) {
    power = power * m;
    p[k] = power.trace();
    double sum = p[k];
    for (int i = 1; i < k; ++i) sum += c[i] * p[k - i];
    c[k] = -sum / k;
  }
  return c;
}

// Coefficients of (lambda - root)^N in the same layout.
std::vector<double> binomial_poly(int n, double root) {
  std::vector<double> c(n + 1, 0.0);
  double binom = 1.0;
  for (int k = 0; k <= n; ++k) {
    c[k] = binom * std::pow(-root, k);
    binom = binom * (n - k) / (k + 1);
  }
  return c;
}

struct Case {
  double w0;
  double ts;
};
// w0 Ts = 0.05, 0.5, 1, 1.5, 3 at a few sample times.
const Case kCases[] = {{5.0, 0.01},   {50.0, 0.01},    {100.0, 0.01}, {150.0, 0.01},
                       {300.0, 0.01}, {1500.0, 0.001}, {30.0, 0.05},  {3.0, 0.5}};

template <int Order>
void expect_poles_at(EsoDiscretisation d, double (*pole)(double w0, double ts)) {
  for (const Case& c : kCases) {
    Eso<double, Order> eso;
    ASSERT_TRUE(eso.configure(2.0, c.w0, c.ts, d));
    const MatrixN<Order> m = to_eigen<Order>(eso.error_dynamics());
    const double root = pole(c.w0, c.ts);
    const std::vector<double> got = char_poly<Order + 1>(m);
    const std::vector<double> want = binomial_poly(Order + 1, root);
    for (int k = 0; k <= Order + 1; ++k) {
      EXPECT_NEAR(got[k], want[k], 1e-12) << "n=" << Order << " w0 Ts=" << c.w0 * c.ts << " coefficient " << k;
    }
    // A root of multiplicity N moves by ~||M|| eps^(1/N) under rounding. The raw matrix mixes
    // entries of order 1 and 1/Ts^n, so solve the similar matrix D M D^-1 with
    // D = diag(1, Ts, Ts^2) (states in units of y): same eigenvalues, entries of order 1.
    MatrixN<Order> scale = MatrixN<Order>::Zero();
    for (int i = 0; i <= Order; ++i) scale(i, i) = std::pow(c.ts, i);
    const auto eig = (scale * m * scale.inverse()).eigenvalues();
    for (int k = 0; k <= Order; ++k) {
      EXPECT_NEAR(std::abs(eig[k] - root), 0.0, 1e-4) << "n=" << Order << " w0 Ts=" << c.w0 * c.ts;
      EXPECT_NEAR(std::abs(eig[k]), std::abs(root), 1e-4);
    }
  }
}

double zoh_pole(double w0, double ts) { return std::exp(-w0 * ts); }
double euler_pole(double w0, double ts) { return 1.0 - w0 * ts; }

TEST(Eso, ZohErrorDynamicsHaveAllPolesAtExpMinusW0TsWhenOrderIsOne) {
  expect_poles_at<1>(EsoDiscretisation::kZeroOrderHold, zoh_pole);
}

TEST(Eso, ZohErrorDynamicsHaveAllPolesAtExpMinusW0TsWhenOrderIsTwo) {
  expect_poles_at<2>(EsoDiscretisation::kZeroOrderHold, zoh_pole);
}

TEST(Eso, EulerErrorDynamicsHaveAllPolesAtOneMinusW0Ts) {
  expect_poles_at<1>(EsoDiscretisation::kEuler, euler_pole);
  expect_poles_at<2>(EsoDiscretisation::kEuler, euler_pole);
}

TEST(Eso, ConfigureRejectsNonPositiveOrNonFiniteParameters) {
  Eso<double, 2> eso;
  EXPECT_FALSE(eso.configure(0.0, 10.0, 0.01));
  EXPECT_FALSE(eso.configure(1.0, -1.0, 0.01));
  EXPECT_FALSE(eso.configure(1.0, 10.0, 0.0));
  EXPECT_FALSE(eso.configure(1.0, NAN, 0.01));
  EXPECT_FALSE(eso.configure(1.0, 10.0, INFINITY));
  EXPECT_FALSE(eso.configured());
  ASSERT_TRUE(eso.configure(1.0, 10.0, 0.01));
  EXPECT_FALSE(eso.configure(-1.0, 10.0, 0.01));
  EXPECT_EQ(eso.b0(), 1.0);  // the failed call kept the previous configuration
}

// Exact ZOH sampling of y^(n) = f(t) + b u with u held over each period and f given at the
// sample instants with slope df (f linear over the period): returns the state at k+1.
struct IntegratorPlant {
  int order;
  double b;
  double ts;
  double x[2] = {0.0, 0.0};  // y, y' (y' used for order 2)
  void step(double u, double f, double df) {
    const double a = f + b * u;  // acceleration at the start of the period
    const double h = ts;
    if (order == 1) {
      x[0] += h * a + 0.5 * h * h * df;
    } else {
      x[0] += h * x[1] + 0.5 * h * h * a + h * h * h / 6.0 * df;
      x[1] += h * a + 0.5 * h * h * df;
    }
  }
};

TEST(Eso, ZohEstimateConvergesToConstantDisturbanceWhilePlantMoves) {
  const double b0 = 4.0, w0 = 60.0, ts = 0.01, f = -9.81;
  Eso<double, 2> eso;
  ASSERT_TRUE(eso.configure(b0, w0, ts));
  IntegratorPlant plant{2, b0, ts};
  auto s = eso.initial_state(0.0, 0.0, 0.0);  // knows nothing of f
  for (int k = 0; k < 400; ++k) {
    const double u = std::sin(0.05 * k);  // keeps the plant accelerating and turning
    eso.step(s, plant.x[0]);
    Eso<double, 2>::record_input(s, u);
    plant.step(u, f, 0.0);
  }
  // On an exactly sampled plant with constant f the error obeys the pole-placed map, so
  // after 400 periods at beta = exp(-0.6) it is ~1e-98 of the initial 9.81: rounding only.
  eso.step(s, plant.x[0]);
  EXPECT_NEAR(s.z[2], f, 1e-9);
  EXPECT_NEAR(s.z[1], plant.x[1], 1e-9);
  EXPECT_NEAR(s.z[0], plant.x[0], 1e-9);
}

TEST(Eso, EulerEstimateConvergesToConstantDisturbanceAtEquilibrium) {
  const double b0 = 2.0, w0 = 20.0, ts = 0.01, f = 3.0;
  Eso<double, 2> eso;
  ASSERT_TRUE(eso.configure(b0, w0, ts, EsoDiscretisation::kEuler));
  IntegratorPlant plant{2, b0, ts};
  const double u = -f / b0;  // holds the plant at rest
  auto s = eso.initial_state(0.0, 0.0, u);
  s.z[2] = 0.0;  // but start the disturbance estimate wrong
  for (int k = 0; k < 2000; ++k) {
    eso.step(s, plant.x[0], u);
    plant.step(u, f, 0.0);
  }
  EXPECT_NEAR(s.z[2], f, 1e-9);
}

// Ramp disturbance f = a t: the estimate settles to f - lag. Closed forms of the steady
// error e = x - z of the disturbance state, solved from e = M e + (ramp's intra-period
// term) on the exactly sampled plant (derivation in the comments of each case):
//   n = 1, ZOH:   e_f = a Ts ((1 + beta)/(1 - beta) - 1/2)
//   n = 1, Euler: e_f = a (2/w0 - Ts/2)
//   n = 2, ZOH:   e_f = a Ts (3/2 (1 + beta)/(1 - beta) - 1/2)
// All tend to the continuous lags 2a/w0 and 3a/w0 as Ts -> 0.
// Runs 60 observer time constants (error ~ (w0 t)^2 e^{-w0 t}, negligible) but no longer, so
// that the growing plant output does not bring rounding (L_{n+1} eps |y|) into the 1e-9 check.
template <int Order>
double ramp_lag(EsoDiscretisation d, double w0, double ts, double a) {
  const int steps = static_cast<int>(60.0 / (w0 * ts)) + 50;
  const double b0 = 1.5;
  Eso<double, Order> eso;
  EXPECT_TRUE(eso.configure(b0, w0, ts, d));
  IntegratorPlant plant{Order, b0, ts};
  auto s = eso.initial_state(0.0, 0.0, 0.0);
  double f = 0.0, u_prev = 0.0;
  for (int k = 0; k < steps; ++k) {
    eso.step(s, plant.x[0], u_prev);  // y(k), u(k-1)
    const double u = 0.3 * std::cos(0.01 * k);
    plant.step(u, f, a);
    f += a * ts;
    u_prev = u;
  }
  eso.step(s, plant.x[0], u_prev);
  return f - s.z[Order];
}

TEST(Eso, RampDisturbanceLagMatchesDiscreteAnalyticValue) {
  const double a = 2.0;
  for (const double w0ts : {0.1, 0.5, 1.0, 3.0}) {
    const double ts = 0.01, w0 = w0ts / ts, beta = std::exp(-w0 * ts);
    const double q = (1.0 + beta) / (1.0 - beta);
    const double zoh1 = ramp_lag<1>(EsoDiscretisation::kZeroOrderHold, w0, ts, a);
    EXPECT_NEAR(zoh1, a * ts * (q - 0.5), 1e-9 * a) << "w0 Ts=" << w0ts;
    const double zoh2 = ramp_lag<2>(EsoDiscretisation::kZeroOrderHold, w0, ts, a);
    EXPECT_NEAR(zoh2, a * ts * (1.5 * q - 0.5), 1e-9 * a) << "w0 Ts=" << w0ts;
  }
  for (const double w0ts : {0.1, 0.5, 1.0}) {  // Euler settles only for w0 Ts < 2
    const double ts = 0.01, w0 = w0ts / ts;
    const double euler1 = ramp_lag<1>(EsoDiscretisation::kEuler, w0, ts, a);
    EXPECT_NEAR(euler1, a * (2.0 / w0 - ts / 2.0), 1e-9 * a) << "w0 Ts=" << w0ts;
  }
  // Sanity of the closed forms against the continuous ESO at small w0 Ts: 2a/w0, 3a/w0.
  const double w0 = 10.0, ts = 0.001;
  EXPECT_NEAR(ramp_lag<1>(EsoDiscretisation::kZeroOrderHold, w0, ts, a), 2 * a / w0, 0.01 * a);
  EXPECT_NEAR(ramp_lag<2>(EsoDiscretisation::kZeroOrderHold, w0, ts, a), 3 * a / w0, 0.01 * a);
}

// Estimation error after `steps` periods on an exact plant, from a wrong initial estimate.
template <int Order>
double error_after(EsoDiscretisation d, double w0ts, int steps) {
  const double ts = 0.01, b0 = 1.0;
  Eso<double, Order> eso;
  EXPECT_TRUE(eso.configure(b0, w0ts / ts, ts, d));
  IntegratorPlant plant{Order, b0, ts};
  auto s = eso.initial_state(0.0, 0.0, 0.0);
  s.z[0] = 1e-3;  // a 1 mm (or mrad) initial error
  for (int k = 0; k < steps; ++k) {
    eso.step(s, plant.x[0], 0.0);
    plant.step(0.0, 0.0, 0.0);
  }
  double e = 0.0;
  for (int i = 0; i <= Order; ++i) {
    e = std::max(e, std::abs(s.z[i] - (i < Order ? plant.x[i] : 0.0)));
  }
  return e;
}

TEST(Eso, EulerObserverDivergesAboveW0TsTwoWhereZohStillConverges) {
  // Theory: Euler poles at 1 - w0 Ts, so |pole| > 1 exactly when w0 Ts > 2.
  EXPECT_LT(error_after<2>(EsoDiscretisation::kEuler, 1.9, 2000), 1e-12);
  EXPECT_GT(error_after<2>(EsoDiscretisation::kEuler, 2.1, 2000), 1e30);
  EXPECT_GT(error_after<1>(EsoDiscretisation::kEuler, 2.1, 2000), 1e30);
  for (const double w0ts : {1.9, 2.1, 2.5, 3.0, 10.0}) {
    EXPECT_LT(error_after<2>(EsoDiscretisation::kZeroOrderHold, w0ts, 2000), 1e-12) << w0ts;
    EXPECT_LT(error_after<1>(EsoDiscretisation::kZeroOrderHold, w0ts, 2000), 1e-12) << w0ts;
  }
}

// Spectral radius of the closed loop LADRC(n = 2) + exactly sampled double integrator
// y'' = b0 u, as a linear map on (plant y, y', ESO state z1..z3, u_prev, y_prev), built by
// stepping each unit basis vector through the real step functions.
double closed_loop_radius(EsoDiscretisation d, double w0ts, double wc, double ts) {
  const double b0 = 1.0 / 0.0117;  // an attitude-like input gain; the radius is independent
  Ladrc<double, 2> ctrl;
  EXPECT_TRUE(ctrl.configure({b0, w0ts / ts, wc}, ts, -INFINITY, INFINITY, d));
  Eigen::Matrix<double, 7, 7> map;
  for (int j = 0; j < 7; ++j) {
    Eigen::Matrix<double, 7, 1> v = Eigen::Matrix<double, 7, 1>::Zero();
    v[j] = 1.0;
    IntegratorPlant plant{2, b0, ts};
    plant.x[0] = v[0];
    plant.x[1] = v[1];
    Ladrc<double, 2>::State s;
    s.z = {v[2], v[3], v[4]};
    s.u_prev = v[5];
    s.y_prev = v[6];
    const double u = ctrl.step(s, plant.x[0], 0.0);
    plant.step(u, 0.0, 0.0);
    map.col(j) << plant.x[0], plant.x[1], s.z[0], s.z[1], s.z[2], s.u_prev, s.y_prev;
  }
  return map.eigenvalues().cwiseAbs().maxCoeff();
}

double first_unstable_w0ts(EsoDiscretisation d, double wc) {
  for (double w0ts = 0.2; w0ts <= 3.0 + 1e-9; w0ts += 0.001) {
    if (closed_loop_radius(d, w0ts, wc, 0.01) >= 1.0) return w0ts;
  }
  return INFINITY;
}

TEST(Eso, EulerClosedLoopLosesStabilityNearW0TsPoint86WhereZohStaysStable) {
  // DESIGN.md section 3 measured 0.86 (wc = 15) and 0.69 (wc = 30); this finds 0.859 and
  // 0.692 at a 0.001 grid.
  const double euler15 = first_unstable_w0ts(EsoDiscretisation::kEuler, 15.0);
  const double euler30 = first_unstable_w0ts(EsoDiscretisation::kEuler, 30.0);
  std::printf("Euler closed loop unstable from w0 Ts = %.3f (wc 15), %.3f (wc 30)\n", euler15, euler30);
  EXPECT_GT(euler15, 0.80);
  EXPECT_LT(euler15, 0.92);
  EXPECT_GT(euler30, 0.62);
  EXPECT_LT(euler30, 0.76);
  EXPECT_LT(euler30, euler15);  // a faster controller tolerates less observer bandwidth
  // Just below the threshold Euler is stable, so the crossing is a real one.
  EXPECT_LT(closed_loop_radius(EsoDiscretisation::kEuler, euler15 - 0.01, 15.0, 0.01), 1.0);
  double zoh_worst = 0.0;
  for (double w0ts = 0.01; w0ts <= 3.0 + 1e-9; w0ts += 0.01) {
    zoh_worst = std::max(zoh_worst, closed_loop_radius(EsoDiscretisation::kZeroOrderHold, w0ts, 15.0, 0.01));
  }
  std::printf("ZOH closed loop: largest spectral radius over w0 Ts in (0, 3] = %.6f\n", zoh_worst);
  EXPECT_LT(zoh_worst, 1.0);
}

}  // namespace
}  // namespace ladrc::control

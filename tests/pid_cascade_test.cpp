// The PID baseline cascade: same hover equilibrium, signs and clamps as the LADRC cascade;
// conditional integration; the velocity loops' filtered derivative.

#include "control/pid_cascade.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "cascade_test_support.hpp"
#include "control/airframe_config.hpp"
#include "table1_constants.hpp"

namespace ladrc::control {
namespace {

using namespace ladrc::testing;
using namespace ladrc::testing::table1;

TEST(PidCascade, ConfigureRefusesNegativeGainsAndMissingLimits) {
  PidCascade<double> pid;
  PidCascadeConfig<double> c = paper_like_pid_config();
  c.gains[loop_index(Loop::kVz)].ki = -1.0;
  EXPECT_FALSE(pid.configure(c));
  c = paper_like_pid_config();
  c.limits.thrust_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(pid.configure(c));
  c = paper_like_pid_config();
  c.derivative_filter_tau = 0.0;
  EXPECT_FALSE(pid.configure(c));
  EXPECT_FALSE(pid.configured());
  EXPECT_TRUE(pid.configure(paper_like_pid_config()));
}

TEST(PidCascade, HoverAtReferenceGivesHoverThrustAndZeroTorquesIndefinitely) {
  PidCascade<double> pid;
  ASSERT_TRUE(pid.configure(paper_like_pid_config()));
  const Measurement<double> y = hover_at(1.0, -2.0, 10.0, 0.3);
  auto s = pid.initial_state(y);
  for (int k = 0; k < 2000; ++k) {
    const CascadeCommand<double> cmd = pid.step(s, y, {1.0, -2.0, 10.0, 0.3});
    ASSERT_EQ(cmd.U[0], kMass * kG) << "period " << k;
    for (int i = 1; i < 4; ++i) ASSERT_EQ(cmd.U[i], 0.0) << "period " << k;
  }
}

TEST(PidCascade, SignsMatchTheLadrcCascadeThroughTheYawRotation) {
  PidCascade<double> pid;
  ASSERT_TRUE(pid.configure(paper_like_pid_config()));
  {  // +x error at psi = 0: pitch forward
    const CascadeCommand<double> cmd = first_command(pid, hover_at(0.0, 0.0, 1.0, 0.0), {1.0, 0.0, 1.0, 0.0});
    EXPECT_GT(cmd.vx_ref, 0.0);
    EXPECT_GT(cmd.ux, 0.0);
    EXPECT_GT(cmd.theta_ref, 0.0);
    EXPECT_GT(cmd.U[2], 0.0);
  }
  {  // +y error at psi = 0: negative roll
    const CascadeCommand<double> cmd = first_command(pid, hover_at(0.0, 0.0, 1.0, 0.0), {0.0, 1.0, 1.0, 0.0});
    EXPECT_GT(cmd.uy, 0.0);
    EXPECT_LT(cmd.phi_ref, 0.0);
    EXPECT_LT(cmd.U[1], 0.0);
  }
  {  // +x error at psi = pi/2: positive roll, which accelerates toward +x
    const double psi = std::numbers::pi / 2;
    const CascadeCommand<double> cmd = first_command(pid, hover_at(0.0, 0.0, 1.0, psi), {1.0, 0.0, 1.0, psi});
    EXPECT_GT(cmd.phi_ref, 0.0);
    EXPECT_LT(std::abs(cmd.theta_ref), 1e-12 * cmd.phi_ref);
    EXPECT_GT(kG * (cmd.theta_ref * std::cos(psi) + cmd.phi_ref * std::sin(psi)), 0.0);
  }
}

TEST(PidCascade, IntegratorHoldsWhileSaturatedAndUnwindsWhenErrorReverses) {
  PidCascade<double> pid;
  const PidCascadeConfig<double> c = paper_like_pid_config();
  ASSERT_TRUE(pid.configure(c));
  const Measurement<double> y = hover_at(0.0, 0.0, 0.0, 0.0);
  auto s = pid.initial_state(y);
  PidLoopState<double>& z_loop = s.loops[loop_index(Loop::kZ)];
  // A 100 m altitude error saturates the z loop at +vertical_speed_max: kp e = 150 >> 3.
  for (int k = 0; k < 500; ++k) {
    const CascadeCommand<double> cmd = pid.step(s, y, {0.0, 0.0, 100.0, 0.0});
    ASSERT_EQ(cmd.vz_ref, c.limits.vertical_speed_max);
    ASSERT_EQ(z_loop.integral, 0.0) << "integrator wound up at period " << k;
  }
  // Reversed error: saturated at the top, but the increment pulls away from the limit, so
  // it integrates at once (ki Ts e = 0.1 * 0.01 * -1).
  pid.step(s, y, {0.0, 0.0, -1.0, 0.0});
  EXPECT_NEAR(z_loop.integral, -0.1 * kTs * 1.0, 1e-15);
  // Unsaturated, the integrator integrates: n periods of e = 0.5 give ki Ts e n.
  auto s2 = pid.initial_state(y);
  for (int k = 0; k < 100; ++k) pid.step(s2, y, {0.0, 0.0, 0.5, 0.0});
  EXPECT_NEAR(s2.loops[loop_index(Loop::kZ)].integral, 0.1 * kTs * 0.5 * 100, 1e-12);
  EXPECT_LT(pid.step(s2, y, {0.0, 0.0, 0.5, 0.0}).vz_ref, c.limits.vertical_speed_max);
}

TEST(PidCascade, VelocityLoopDerivativeIsFilteredBackwardDifference) {
  // Only kd on vx; a velocity step of dv at one period gives raw = dv / Ts, then the first-
  // order low-pass (tau = 5 Ts by default, a = 1 - e^{-1/5}) decays it geometrically:
  //   u(k) = -kd a (1 - a)^k dv / Ts.
  PidCascadeConfig<double> c = paper_like_pid_config();
  c.gains[loop_index(Loop::kX)] = {0.0, 0.0, 0.0};  // vx_ref = 0
  c.gains[loop_index(Loop::kVx)] = {0.0, 0.0, 0.01};
  PidCascade<double> pid;
  ASSERT_TRUE(pid.configure(c));
  Measurement<double> y = hover_at(0.0, 0.0, 0.0, 0.0);
  auto s = pid.initial_state(y);
  const double dv = 0.2, a = 1.0 - std::exp(-1.0 / 5.0);
  y.dx = dv;
  for (int k = 0; k < 20; ++k) {
    const CascadeCommand<double> cmd = pid.step(s, y, {});
    EXPECT_NEAR(cmd.ux, -0.01 * a * std::pow(1 - a, k) * dv / kTs, 1e-12) << "period " << k;
  }
  // An explicit tau changes the decay accordingly.
  c.derivative_filter_tau = 0.1;
  ASSERT_TRUE(pid.configure(c));
  y.dx = 0.0;
  s = pid.initial_state(y);
  y.dx = dv;
  const double a10 = 1.0 - std::exp(-kTs / 0.1);
  EXPECT_NEAR(pid.step(s, y, {}).ux, -0.01 * a10 * dv / kTs, 1e-12);
}

TEST(PidCascade, EveryLoopRespectsItsClampUnderHugeErrors) {
  PidCascade<double> pid;
  const PidCascadeConfig<double> c = paper_like_pid_config();
  ASSERT_TRUE(pid.configure(c));
  auto s = pid.initial_state(hover_at(0.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < 400; ++k) {
    const HugeErrorPeriod p = huge_error_period(k);
    expect_within_limits(pid.step(s, p.y, p.r), c.limits);
  }
}

TEST(PidCascade, AttitudeModeAndNonFiniteInputs) {
  PidCascade<double> pid;
  ASSERT_TRUE(pid.configure(paper_like_pid_config()));
  Measurement<double> y = hover_at(0.0, 0.0, 1.0, 0.0);
  auto s = pid.initial_state(y);
  const Setpoint<double> r = attitude_setpoint(5.0, 5.0, 1.0, 0.0, 0.1, -0.2);
  const CascadeCommand<double> cmd = pid.step(s, y, r);
  EXPECT_EQ(cmd.theta_ref, 0.1);
  EXPECT_EQ(cmd.phi_ref, -0.2);
  EXPECT_EQ(s.loops[loop_index(Loop::kX)].integral, 0.0);  // x loop not stepped
  EXPECT_GT(cmd.U[2], 0.0);
  EXPECT_LT(cmd.U[1], 0.0);
  const auto before = s;
  std::array<double, 12> inf_state{};
  inf_state.fill(std::numeric_limits<double>::infinity());
  const Measurement<double> bad = measurement_from_state(inf_state);
  const CascadeCommand<double> held = pid.step(s, bad, r);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(held.U[i], cmd.U[i]);
  for (int i = 0; i < kLoopCount; ++i) {
    EXPECT_EQ(s.loops[i].integral, before.loops[i].integral);
    EXPECT_EQ(s.loops[i].prev_measurement, before.loops[i].prev_measurement);
  }
}

TEST(PidCascade, FloatInstantiationHovers) {
  const PidCascadeConfig<float> c =
      pid_cascade_config(airframe<float>(), in_float(paper_like_pid_config().gains), 0.01f);
  PidCascade<float> pid;
  ASSERT_TRUE(pid.configure(c));
  Measurement<float> y{};
  auto s = pid.initial_state(y);
  const CascadeCommand<float> cmd = pid.step(s, y, {});
  EXPECT_EQ(cmd.U[0], c.hover_thrust);
  EXPECT_EQ(cmd.U[1], 0.0f);
}

}  // namespace
}  // namespace ladrc::control

// The nine-loop LADRC cascade: hover equilibrium, signs through the yaw rotation, clamps,
// attitude mode, and a closed loop on a small-angle model.

#include "control/ladrc_cascade.hpp"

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

TEST(LadrcCascade, ConfigureRefusesMissingLimitsAndBadGains) {
  LadrcCascade<double> cascade;
  CascadeConfig<double> c = paper_like_ladrc_config();
  c.limits = CascadeLimits<double>{};
  EXPECT_FALSE(cascade.configure(c));
  c = paper_like_ladrc_config();
  c.gains[loop_index(Loop::kPsi)].w0 = -1.0;
  EXPECT_FALSE(cascade.configure(c));
  c = paper_like_ladrc_config();
  c.hover_thrust = 2 * c.limits.thrust_max;
  EXPECT_FALSE(cascade.configure(c));
  EXPECT_FALSE(cascade.configured());
  EXPECT_TRUE(cascade.configure(paper_like_ladrc_config()));
}

TEST(LadrcCascade, HoverAtReferenceGivesHoverThrustAndZeroTorquesIndefinitely) {
  for (const auto disc : {EsoDiscretisation::kZeroOrderHold, EsoDiscretisation::kEuler}) {
    LadrcCascade<double> cascade;
    CascadeConfig<double> c = paper_like_ladrc_config();
    c.discretisation = disc;
    ASSERT_TRUE(cascade.configure(c));
    const Measurement<double> y = hover_at(1.0, -2.0, 10.0, 0.3);
    const Setpoint<double> r{1.0, -2.0, 10.0, 0.3};
    auto s = cascade.initial_state(y);
    // The vz observer starts at the disturbance that balances hover: -b0 m g = -g here.
    EXPECT_NEAR(LadrcCascade<double>::disturbance_estimate(s, Loop::kVz), -kG, 1e-12);
    for (int k = 0; k < 2000; ++k) {
      const CascadeCommand<double> cmd = cascade.step(s, y, r);
      ASSERT_NEAR(cmd.U[0], kMass * kG, 1e-12 * kMass * kG) << "period " << k;
      for (int i = 1; i < 4; ++i) ASSERT_EQ(cmd.U[i], 0.0) << "period " << k;
      ASSERT_EQ(cmd.theta_ref, 0.0);
      ASSERT_EQ(cmd.phi_ref, 0.0);
    }
  }
}

TEST(LadrcCascade, PositiveXErrorPitchesForwardAtZeroYaw) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  const CascadeCommand<double> cmd = first_command(cascade, hover_at(0.0, 0.0, 1.0, 0.0), {1.0, 0.0, 1.0, 0.0});
  EXPECT_GT(cmd.vx_ref, 0.0);
  EXPECT_GT(cmd.ux, 0.0);
  EXPECT_GT(cmd.theta_ref, 0.0);
  EXPECT_EQ(cmd.phi_ref, 0.0);
  EXPECT_GT(cmd.U[2], 0.0);  // pitch torque toward the positive theta setpoint
  // First period from a consistent observer: vx_ref = wc_x (r - x) / b0 exactly.
  EXPECT_NEAR(cmd.vx_ref, 0.6 * 1.0, 1e-12);
}

TEST(LadrcCascade, PositiveYErrorRollsNegativeAtZeroYaw) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  const CascadeCommand<double> cmd = first_command(cascade, hover_at(0.0, 0.0, 1.0, 0.0), {0.0, 1.0, 1.0, 0.0});
  EXPECT_GT(cmd.vy_ref, 0.0);
  EXPECT_GT(cmd.uy, 0.0);
  EXPECT_LT(cmd.phi_ref, 0.0);  // ddy ~ -g phi at psi = 0
  EXPECT_NEAR(cmd.theta_ref, 0.0, 1e-15);
  EXPECT_LT(cmd.U[1], 0.0);
}

TEST(LadrcCascade, XErrorAtQuarterTurnYawRollsTowardPlusX) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  const double psi = std::numbers::pi / 2;
  const CascadeCommand<double> cmd = first_command(cascade, hover_at(0.0, 0.0, 1.0, psi), {1.0, 0.0, 1.0, psi});
  EXPECT_GT(cmd.phi_ref, 0.0);
  EXPECT_LT(std::abs(cmd.theta_ref), 1e-12 * cmd.phi_ref);
  // Small-angle plant: ddx ~ g (th cos psi + phi sin psi), ddy ~ g (th sin psi - phi cos psi).
  const double ddx = kG * (cmd.theta_ref * std::cos(psi) + cmd.phi_ref * std::sin(psi));
  const double ddy = kG * (cmd.theta_ref * std::sin(psi) - cmd.phi_ref * std::cos(psi));
  EXPECT_NEAR(ddx, kG * cmd.ux, 1e-12);
  EXPECT_GT(ddx, 0.0);
  EXPECT_NEAR(ddy, 0.0, 1e-12);
}

TEST(LadrcCascade, YawRotationDeliversWorldTiltAtAnyYaw) {
  for (const double psi : {-2.5, -0.7, 0.0, 0.1, 1.2, 3.0}) {
    const double ux = 0.13, uy = -0.07;
    const auto a = tilt_to_attitude(ux, uy, psi);
    EXPECT_NEAR(a.theta * std::cos(psi) + a.phi * std::sin(psi), ux, 1e-15);
    EXPECT_NEAR(a.theta * std::sin(psi) - a.phi * std::cos(psi), uy, 1e-15);
  }
}

TEST(LadrcCascade, EveryLoopRespectsItsClampUnderHugeErrors) {
  LadrcCascade<double> cascade;
  const CascadeConfig<double> c = paper_like_ladrc_config();
  ASSERT_TRUE(cascade.configure(c));
  const CascadeLimits<double>& lim = c.limits;
  auto s = cascade.initial_state(hover_at(0.0, 0.0, 0.0, 0.0));
  bool hit_top[4] = {false, false, false, false};
  for (int k = 0; k < 400; ++k) {
    const HugeErrorPeriod p = huge_error_period(k);
    const CascadeCommand<double> cmd = cascade.step(s, p.y, p.r);
    expect_within_limits(cmd, lim);
    // The rotation preserves the norm of (u_x, u_y).
    EXPECT_LE(std::hypot(cmd.theta_ref, cmd.phi_ref), std::sqrt(2.0) * lim.tilt_max + 1e-15);
    hit_top[0] = hit_top[0] || cmd.U[0] == lim.thrust_max || cmd.U[0] == 0.0;
    hit_top[1] = hit_top[1] || std::abs(cmd.U[1]) == lim.roll_torque_max;
    hit_top[2] = hit_top[2] || std::abs(cmd.U[2]) == lim.pitch_torque_max;
    hit_top[3] = hit_top[3] || std::abs(cmd.U[3]) == lim.yaw_torque_max;
  }
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(hit_top[i]) << "U" << i + 1 << " never saturated";
}

TEST(LadrcCascade, AttitudeModePassesReferencesStraightToAngleLoops) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  Measurement<double> y = hover_at(0.5, -0.5, 1.0, 0.2);
  auto s = cascade.initial_state(y);
  y.x = 3.0;  // a position error the x loop would act on, were it stepped
  const auto x_before = s.translation[loop_index(Loop::kX)];
  const auto vx_before = s.translation[loop_index(Loop::kVx)];
  const CascadeCommand<double> cmd = cascade.step(s, y, attitude_setpoint(0.0, 0.0, 1.0, 0.2, 0.1, -0.2));
  EXPECT_EQ(cmd.theta_ref, 0.1);
  EXPECT_EQ(cmd.phi_ref, -0.2);
  EXPECT_GT(cmd.U[2], 0.0);
  EXPECT_LT(cmd.U[1], 0.0);
  EXPECT_EQ(cmd.vx_ref, 0.0);
  EXPECT_EQ(s.translation[loop_index(Loop::kX)].z, x_before.z);
  EXPECT_EQ(s.translation[loop_index(Loop::kVx)].z, vx_before.z);
  EXPECT_NEAR(cmd.U[0], kMass * kG, 1e-9);  // altitude still held
}

TEST(LadrcCascade, NonFiniteMeasurementIsRefusedLoopByLoop) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  const Measurement<double> y = hover_at(0.0, 0.0, 1.0, 0.0);
  auto s = cascade.initial_state(y);
  const CascadeCommand<double> good = cascade.step(s, y, {0.2, 0.0, 1.0, 0.0});
  const auto before = s;
  std::array<double, 12> nan_state{};
  nan_state.fill(std::numeric_limits<double>::quiet_NaN());
  const Measurement<double> bad = measurement_from_state(nan_state);
  const CascadeCommand<double> cmd = cascade.step(s, bad, {0.2, 0.0, 1.0, 0.0});
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cmd.U[i], good.U[i]);
  for (int i = 0; i < LadrcCascade<double>::kFirstOrderLoops; ++i) {
    EXPECT_EQ(s.translation[i].z, before.translation[i].z);
  }
  for (int i = 0; i < LadrcCascade<double>::kSecondOrderLoops; ++i) {
    EXPECT_EQ(s.attitude[i].z, before.attitude[i].z);
  }
}

// Closed loop on the small-angle model of DESIGN.md section 2 (translational rows with
// sin ~ angle, cos ~ 1; rigid-body coupling dropped), forward Euler at 1 ms inside
// each 10 ms period: x, y, z and yaw steps settle together, the tilt commands rotated through
// the 0.5 rad yaw.
TEST(LadrcCascade, SmallAngleModelSettlesOnPositionAndYawSteps) {
  LadrcCascade<double> cascade;
  ASSERT_TRUE(cascade.configure(paper_like_ladrc_config()));
  std::array<double, 12> x{};  // the small-angle plant's state, in measurement order
  Measurement<double> y = measurement_from_state(x);
  auto s = cascade.initial_state(y);
  const Setpoint<double> r{1.0, -1.0, 2.0, 0.5};
  for (int k = 0; k < 3000; ++k) {  // 30 s
    const CascadeCommand<double> cmd = cascade.step(s, y, r);
    for (int sub = 0; sub < 10; ++sub) {
      const double h = kTs / 10;
      const double phi = y.phi, theta = y.theta, psi = y.psi;
      const double acc_x = (theta * std::cos(psi) + phi * std::sin(psi)) * cmd.U[0] / kMass;
      const double acc_y = (theta * std::sin(psi) - phi * std::cos(psi)) * cmd.U[0] / kMass;
      const double acc_z = cmd.U[0] / kMass - kG;
      const double acc[6] = {cmd.U[1] / kJx, cmd.U[2] / kJy, cmd.U[3] / kJz, acc_x, acc_y, acc_z};
      for (int axis = 0; axis < 6; ++axis) {
        x[2 * axis] += h * x[2 * axis + 1];
        x[2 * axis + 1] += h * acc[axis];
      }
      y = measurement_from_state(x);
    }
  }
  EXPECT_NEAR(y.x, 1.0, 1e-3);
  EXPECT_NEAR(y.y, -1.0, 1e-3);
  EXPECT_NEAR(y.z, 2.0, 1e-3);
  EXPECT_NEAR(y.psi, 0.5, 1e-3);
}

TEST(LadrcCascade, FloatInstantiationHoversLikeTheDoubleOne) {
  // The firmware build: the same header with T = float.
  const CascadeConfig<float> c =
      ladrc_cascade_config(airframe<float>(), in_float(paper_like_ladrc_config().gains), 0.01f);
  LadrcCascade<float> cascade;
  ASSERT_TRUE(cascade.configure(c));
  Measurement<float> y{};
  y.z = 1.0f;
  auto s = cascade.initial_state(y);
  for (int k = 0; k < 500; ++k) {
    const CascadeCommand<float> cmd = cascade.step(s, y, {0.0f, 0.0f, 1.0f, 0.0f});
    ASSERT_NEAR(cmd.U[0], c.hover_thrust, 1e-5f * c.hover_thrust);
    ASSERT_EQ(cmd.U[2], 0.0f);
  }
}

}  // namespace
}  // namespace ladrc::control

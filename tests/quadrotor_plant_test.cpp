// The plant against analytic expectations: equilibrium, torque signs, gyroscopic coupling,
// free fall, RK4's fourth-order convergence, faults and parameter variation.

#include "plant/quadrotor_plant.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace ladrc::plant {
namespace {

RotorVector hover_speeds(const QuadrotorParams& p) { return RotorVector::Constant(p.hover_rotor_speed()); }
const RotorVector kHealthy = RotorVector::Ones();

TEST(QuadrotorPlant, HoverHoldsStillFor10Seconds) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  StateVector x = StateVector::Zero();
  x[kZ] = 1.0;
  const HeldInputs held = plant.hold(hover_speeds(p), kHealthy);
  const Disturbances none;
  for (int k = 0; k < 1000; ++k) plant.step(x, k * p.sample_time, held, none);
  StateVector expected = StateVector::Zero();
  expected[kZ] = 1.0;
  EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(QuadrotorPlant, BodyTorquesGiveExpectedAngularAccelerations) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  const StateVector x = StateVector::Zero();
  HeldInputs u;
  u.commands = {p.mass * p.gravity, 0.02, -0.03, 0.004};
  const StateVector dx = plant.derivative(x, u, ForceVector::Zero());
  EXPECT_NEAR(dx[kDphi], 0.02 / p.inertia_x, 1e-12);
  EXPECT_NEAR(dx[kDtheta], -0.03 / p.inertia_y, 1e-12);
  EXPECT_NEAR(dx[kDpsi], 0.004 / p.inertia_z, 1e-12);
  EXPECT_NEAR(dx[kDz], 0.0, 1e-12);
}

TEST(QuadrotorPlant, RotorPairsProduceTheSignsOfTheMixer) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  const double w = p.hover_rotor_speed();
  const double up = w * 1.01, down = w * 0.99;
  auto accel = [&](RotorVector speeds) {
    return plant.derivative(StateVector::Zero(), plant.hold(speeds, kHealthy), ForceVector::Zero());
  };
  // Rotors 1 and 4 faster: U2 = b l (s1 - s2 - s3 + s4) > 0, a positive roll.
  EXPECT_GT(accel(RotorVector(up, down, down, up))[kDphi], 0.0);
  // Rotors 3 and 4 faster: U3 = b l (-s1 - s2 + s3 + s4) > 0, a positive pitch.
  EXPECT_GT(accel(RotorVector(down, down, up, up))[kDtheta], 0.0);
  // Rotors 2 and 4 faster: U4 = d (-s1 + s2 - s3 + s4) > 0, a positive yaw.
  EXPECT_GT(accel(RotorVector(down, up, down, up))[kDpsi], 0.0);
  // A positive pitch at zero yaw tilts thrust toward +x; a positive roll toward -y.
  StateVector pitched = StateVector::Zero();
  pitched[kTheta] = 0.1;
  StateVector rolled = StateVector::Zero();
  rolled[kPhi] = 0.1;
  const HeldInputs held = plant.hold(hover_speeds(p), kHealthy);
  EXPECT_NEAR(plant.derivative(pitched, held, ForceVector::Zero())[kDx], std::sin(0.1) * p.gravity, 1e-12);
  EXPECT_NEAR(plant.derivative(rolled, held, ForceVector::Zero())[kDy], -std::sin(0.1) * p.gravity, 1e-12);
}

TEST(QuadrotorPlant, GyroscopicTermHasTheDesignSign) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  // Omega_r = w1 - w2 + w3 - w4 > 0 with zero net torque from the mixer on roll/pitch.
  const double w = p.hover_rotor_speed();
  const RotorVector speeds(w + 10.0, w - 10.0, w + 10.0, w - 10.0);
  const HeldInputs held = plant.hold(speeds, kHealthy);
  ASSERT_NEAR(held.residual_rotor_speed, 40.0, 1e-9);
  StateVector x = StateVector::Zero();
  x[kDtheta] = 0.5;
  x[kDphi] = 0.0;
  const StateVector pitching = plant.derivative(x, held, ForceVector::Zero());
  // ddphi = a2 Omega_r dtheta + b1 U2, with U2 from the unequal pairs.
  const double roll_from_torque = held.commands[1] / p.inertia_x;
  EXPECT_NEAR(pitching[kDphi] - roll_from_torque, p.rotor_inertia / p.inertia_x * 40.0 * 0.5, 1e-12);
  x[kDtheta] = 0.0;
  x[kDphi] = 0.5;
  const StateVector rolling = plant.derivative(x, held, ForceVector::Zero());
  const double pitch_from_torque = held.commands[2] / p.inertia_y;
  EXPECT_NEAR(rolling[kDtheta] - pitch_from_torque, -p.rotor_inertia / p.inertia_y * 40.0 * 0.5, 1e-12);
}

TEST(QuadrotorPlant, FreeFallFollowsTheParabola) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  StateVector x = StateVector::Zero();
  x[kZ] = 100.0;
  const HeldInputs off = plant.hold(RotorVector::Zero(), kHealthy);
  const Disturbances none;
  const int steps = 200;
  for (int k = 0; k < steps; ++k) plant.step(x, k * p.sample_time, off, none);
  const double t = steps * p.sample_time;
  // RK4 integrates a constant acceleration exactly.
  EXPECT_NEAR(x[kZ], 100.0 - 0.5 * p.gravity * t * t, 1e-9);
  EXPECT_NEAR(x[kDz], -p.gravity * t, 1e-9);
  EXPECT_NEAR(x[kX], 0.0, 1e-15);
}

TEST(QuadrotorPlant, Rk4GlobalErrorFallsSixteenfoldWhenTheStepHalves) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  // A tumbling, translating trajectory that exercises every nonlinear term.
  StateVector x0 = StateVector::Zero();
  x0[kPhi] = 0.3;
  x0[kDphi] = 2.0;
  x0[kTheta] = -0.2;
  x0[kDtheta] = 3.0;
  x0[kDpsi] = -4.0;
  x0[kDx] = 1.0;
  const double w = p.hover_rotor_speed();
  const HeldInputs held = plant.hold(RotorVector(w * 1.05, w * 0.9, w * 1.1, w * 0.97), kHealthy);
  const Disturbances none;
  const double horizon = 1.0;
  auto solve = [&](int steps) {
    StateVector x = x0;
    plant.integrate(x, 0.0, horizon, steps, held, none);
    return x;
  };
  const StateVector reference = solve(12800);
  const double coarse = (solve(50) - reference).norm();
  const double fine = (solve(100) - reference).norm();
  const double ratio = coarse / fine;
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);
}

TEST(QuadrotorPlant, SubstepsSplitThePeriod) {
  QuadrotorParams p;
  p.substeps = 4;
  const QuadrotorPlant plant(p);
  StateVector a = StateVector::Zero();
  a[kDphi] = 3.0;
  StateVector b = a;
  const HeldInputs held = plant.hold(hover_speeds(p) * 1.02, kHealthy);
  const Disturbances none;
  plant.step(a, 0.0, held, none);
  plant.integrate(b, 0.0, p.sample_time, 4, held, none);
  EXPECT_EQ(a, b);
}

TEST(QuadrotorPlant, RotorEffectivenessScalesThatRotorsThrust) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  const RotorVector speeds = hover_speeds(p);
  const HeldInputs healthy = plant.hold(speeds, kHealthy);
  const HeldInputs faulty = plant.hold(speeds, RotorVector(0.8, 1.0, 1.0, 1.0));
  const double s = speeds[0] * speeds[0];
  EXPECT_NEAR(healthy.commands[0] - faulty.commands[0], 0.2 * p.thrust_coeff * s, 1e-12);
  // Losing rotor 1 (+ in U2, - in U3, - in U4) rolls negative, pitches and yaws positive.
  EXPECT_LT(faulty.commands[1], 0.0);
  EXPECT_GT(faulty.commands[2], 0.0);
  EXPECT_GT(faulty.commands[3], 0.0);
  // The gyroscopic speed is the rotors' speed, which a thrust loss does not change.
  EXPECT_EQ(healthy.residual_rotor_speed, faulty.residual_rotor_speed);
}

TEST(QuadrotorPlant, MassScaleChangesTheTruePlantOnly) {
  const QuadrotorParams p;
  const QuadrotorPlant heavy(p, PlantVariation{1.3, 0.7});
  EXPECT_NEAR(heavy.params().mass, 1.3 * p.mass, 1e-15);
  EXPECT_NEAR(heavy.params().inertia_z, 0.7 * p.inertia_z, 1e-15);
  EXPECT_EQ(heavy.params().rotor_inertia, p.rotor_inertia);
  // Nominal hover thrust no longer holds a 30 % heavier aircraft: ddz = g (1/1.3 - 1).
  const StateVector dx =
      heavy.derivative(StateVector::Zero(), heavy.hold(hover_speeds(p), kHealthy), ForceVector::Zero());
  EXPECT_NEAR(dx[kDz], p.gravity * (1.0 / 1.3 - 1.0), 1e-12);
  HeldInputs torque;
  torque.commands = {0.0, 0.01, 0.0, 0.0};
  EXPECT_NEAR(heavy.derivative(StateVector::Zero(), torque, ForceVector::Zero())[kDphi], 0.01 / (0.7 * p.inertia_x),
              1e-12);
}

TEST(QuadrotorPlant, DisturbanceAddsToTheSecondOrderRows) {
  const QuadrotorParams p;
  const QuadrotorPlant plant(p);
  ForceVector w;
  w << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  const HeldInputs held = plant.hold(hover_speeds(p), kHealthy);
  const StateVector dx = plant.derivative(StateVector::Zero(), held, w);
  EXPECT_NEAR(dx[kDphi], 1.0, 1e-12);
  EXPECT_NEAR(dx[kDtheta], 2.0, 1e-12);
  EXPECT_NEAR(dx[kDpsi], 3.0, 1e-12);
  EXPECT_NEAR(dx[kDx], 4.0, 1e-12);
  EXPECT_NEAR(dx[kDy], 5.0, 1e-12);
  EXPECT_NEAR(dx[kDz], 6.0, 1e-12);
}

}  // namespace
}  // namespace ladrc::plant

namespace ladrc::plant {
namespace {

// RK4's amplification of dwa/dt = -wa/tau over one step h, z = h/tau: the Taylor polynomial
// of e^-z to fourth order. |R(z) - e^-z| <= z^5/120 (alternating series, 0 < z < 1), and with
// both in (0, 1), |R^k - e^-kz| <= k |R - e^-z|: the bound the step response is held to.
double rk4_decay(double z) { return 1.0 - z + z * z / 2.0 - z * z * z / 6.0 + z * z * z * z / 24.0; }

std::array<double, 4> all(double v) { return {v, v, v, v}; }

TEST(QuadrotorPlant, LaggedRotorSpeedStepResponseIsTheFirstOrderExponentialWithinRk4sBound) {
  for (int substeps : {1, 4}) {
    QuadrotorParams p;
    p.motor_time_constant = 0.05;
    p.substeps = substeps;
    const QuadrotorPlant plant(p);
    const double wa0 = plant.initial_rotor_speed();
    const double w = wa0 + 150.0;
    StateVector x = StateVector::Zero();
    std::array<double, 4> wa = all(wa0);
    const double z = p.sample_time / substeps / p.motor_time_constant;
    const Disturbances none;
    for (int k = 1; k <= 60; ++k) {
      plant.step_lagged(x, wa, (k - 1) * p.sample_time, all(w), kHealthy, none);
      const int n = k * substeps;  // RK4 steps so far
      const double exact = w + (wa0 - w) * std::exp(-k * p.sample_time / p.motor_time_constant);
      const double bound = std::abs(wa0 - w) * n * std::pow(z, 5) / 120.0;
      for (int i = 0; i < 4; ++i) {
        EXPECT_LE(std::abs(wa[i] - exact), bound) << "period " << k << ", substeps " << substeps;
        // RK4 on a linear law is its amplification exactly, to rounding.
        EXPECT_NEAR(wa[i], w + (wa0 - w) * std::pow(rk4_decay(z), n), 1e-9) << "period " << k;
      }
    }
  }
}

TEST(QuadrotorPlant, AccelerationLimitRampsAtExactlyTheLimitUntilTheFirstOrderLawTakesOver) {
  QuadrotorParams p;
  p.motor_time_constant = 0.05;
  p.rotor_accel_max = 2000.0;
  const QuadrotorPlant plant(p);
  const double wa0 = plant.initial_rotor_speed();
  // (w - wa)/tau = 6000 > a: the rotor ramps at a = 20 rad/s per period until w - wa = a tau
  // = 100 rad/s, 10 periods later (t_s = 0.1 s), then decays as w - a tau e^-(t - t_s)/tau.
  const double w = wa0 + 300.0;
  StateVector x = StateVector::Zero();
  std::array<double, 4> wa = all(wa0);
  const Disturbances none;
  for (int k = 1; k <= 10; ++k) {
    plant.step_lagged(x, wa, (k - 1) * p.sample_time, all(w), kHealthy, none);
    EXPECT_NEAR(wa[0], wa0 + 2000.0 * k * p.sample_time, 1e-10) << "period " << k;
  }
  const double z = p.sample_time / p.motor_time_constant;
  for (int k = 11; k <= 40; ++k) {
    plant.step_lagged(x, wa, (k - 1) * p.sample_time, all(w), kHealthy, none);
    const double exact = w - 100.0 * std::exp(-(k - 10) * z);
    EXPECT_LE(std::abs(wa[0] - exact), 100.0 * (k - 10) * std::pow(z, 5) / 120.0 + 1e-9) << "period " << k;
  }
}

TEST(QuadrotorPlant, RotorsStartAtTheTruePlantsHoverSpeedClampedToWmax) {
  QuadrotorParams p;
  p.motor_time_constant = 0.03;
  EXPECT_EQ(QuadrotorPlant(p).initial_rotor_speed(), p.hover_rotor_speed());
  const QuadrotorPlant heavy(p, {1.3, 1.0});
  EXPECT_NEAR(heavy.initial_rotor_speed(), std::sqrt(1.3) * p.hover_rotor_speed(), 1e-9);
  p.rotor_speed_max = 1.1 * p.hover_rotor_speed();  // below the heavy plant's hover speed
  EXPECT_EQ(QuadrotorPlant(p, {1.3, 1.0}).initial_rotor_speed(), p.rotor_speed_max);
}

TEST(QuadrotorPlant, LaggedRotorsAtTheirCommandFlyBitForBitLikeTheHeldModel) {
  QuadrotorParams p;
  const QuadrotorPlant held_plant(p);
  p.motor_time_constant = 0.03;
  const QuadrotorPlant lagged_plant(p);
  const double w = p.hover_rotor_speed();
  const std::array<double, 4> speeds = {w * 1.01, w * 0.99, w * 1.02, w};
  std::array<double, 4> wa = speeds;  // already at the command: dwa/dt = 0 at every stage
  StateVector a = StateVector::Zero(), b = StateVector::Zero();
  const Disturbances none;
  const HeldInputs held = held_plant.hold(speeds, kHealthy);
  for (int k = 0; k < 100; ++k) {
    held_plant.step(a, k * p.sample_time, held, none);
    lagged_plant.step_lagged(b, wa, k * p.sample_time, speeds, kHealthy, none);
  }
  for (int i = 0; i < kStateSize; ++i) EXPECT_EQ(a[i], b[i]) << kStateNames[i];
  for (int i = 0; i < 4; ++i) EXPECT_EQ(wa[i], speeds[i]);
}

}  // namespace
}  // namespace ladrc::plant

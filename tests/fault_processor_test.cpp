// The time-delay-control fault processor (control/fault_processor.hpp): the law on ideal
// measurements, the estimate against the analytic deficit of a weak rotor in the closed loop,
// transparency without a fault, exact restoration of plain LADRC when off, and the bounded
// effect of measurement noise.

#include "control/fault_processor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "config/gains_file.hpp"
#include "config/scenario_loader.hpp"
#include "control/airframe_config.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/trace_recorder.hpp"
#include "test_support.hpp"

namespace ladrc::objectives {
namespace {

const plant::QuadrotorParams kNominal;

control::FaultProcessorConfig<double> nominal_config(double filter_tau) {
  return control::fault_processor_config(kNominal.airframe(), kNominal.sample_time, filter_tau);
}

simulation::Scenario hover(double duration) {
  simulation::Scenario s;
  s.name = "fault_processor_hover";
  s.duration = duration;
  s.initial_state[plant::kZ] = 1.0;
  s.references[static_cast<int>(simulation::Channel::kZ)].initial = 1.0;
  return s;
}

// Keeps the last period's commands and rotor speeds, and the worst |U_A - U| from t_from on.
struct CommandRecorder {
  double t_from = 0.0;
  double worst_difference = 0.0;
  std::array<double, 4> u{}, u_a{}, w{}, alpha{};
  template <class State>
  void record(const simulation::PeriodRecord<State>& r) {
    u = r.command.U;
    u_a = r.mixer_command;
    for (int i = 0; i < 4; ++i) {
      w[i] = r.rotor_speeds[i];
      alpha[i] = r.effectiveness[i];
      if (r.t >= t_from) worst_difference = std::max(worst_difference, std::abs(u_a[i] - u[i]));
    }
  }
};

// The largest |r - x| of the true position from t_from on [m].
struct PeakPositionError {
  double t_from = 0.0;
  double worst = 0.0;
  template <class State>
  void record(const simulation::PeriodRecord<State>& r) {
    if (r.t < t_from) return;
    double e2 = 0.0;
    for (int c = 0; c < 3; ++c) e2 += std::pow(r.references[c] - r.state[simulation::kChannelState[c]], 2);
    worst = std::max(worst, std::sqrt(e2));
  }
};

TEST(FaultProcessor, RefusesAnInvalidConfiguration) {
  control::FaultProcessor<double> fp;
  auto c = nominal_config(0.1);
  c.filter_tau = -0.1;
  EXPECT_FALSE(fp.configure(c));
  c = nominal_config(0.1);
  c.mass = 0.0;
  EXPECT_FALSE(fp.configure(c));
  c = nominal_config(0.1);
  c.limits.thrust_max = std::nan("");
  EXPECT_FALSE(fp.configure(c));
  EXPECT_FALSE(fp.configured());
  EXPECT_TRUE(fp.configure(nominal_config(0.0)));
  EXPECT_EQ(fp.filter_gain(), 1.0);
}

TEST(FaultProcessor, PassesCommandsThroughExactlyInAStillHover) {
  control::FaultProcessor<double> fp;
  ASSERT_TRUE(fp.configure(nominal_config(0.1)));
  control::Measurement<double> y{};
  y.z = 1.0;
  const std::array<double, 4> u = {kNominal.mass * kNominal.gravity, 0.0, 0.0, 0.0};
  auto s = fp.initial_state(y, u);
  for (int k = 0; k < 100; ++k) {
    const auto u_a = fp.step(s, y, u);
    for (int j = 0; j < 4; ++j) ASSERT_NEAR(u_a[j], u[j], 1e-12) << "axis " << j << " period " << k;
  }
}

TEST(FaultProcessor, UnfilteredEstimateIsTheDeficitOfTheLastPeriodOnAnIdealPlant) {
  // Ideal decoupled plant (2.5)/(Remark 3.1), level: over a period the delivered command is
  // U_A + deficit. Thrust and one torque axis at a time, so that every coupling term (a
  // product of two rates) is zero. Unfiltered, the processor reads the deficit off one
  // difference, and from then on the plant receives exactly U.
  const double ts = kNominal.sample_time, m = kNominal.mass, g = kNominal.gravity;
  const double inertia[3] = {kNominal.inertia_x, kNominal.inertia_y, kNominal.inertia_z};
  double control::Measurement<double>::*const rate[3] = {
      &control::Measurement<double>::dphi, &control::Measurement<double>::dtheta, &control::Measurement<double>::dpsi};
  for (int axis = 1; axis <= 3; ++axis) {
    control::FaultProcessor<double> fp;
    ASSERT_TRUE(fp.configure(nominal_config(0.0)));
    std::array<double, 4> deficit{-1.2, 0.0, 0.0, 0.0}, u{m * g + 0.5, 0.0, 0.0, 0.0};
    deficit[axis] = axis == 3 ? 0.004 : 0.03 * (axis == 1 ? 1.0 : -1.0);  // [N m]
    u[axis] = axis == 3 ? 0.01 : 0.1;
    control::Measurement<double> y{};
    auto s = fp.initial_state(y, {m * g, 0.0, 0.0, 0.0});
    std::array<double, 4> u_a = fp.step(s, y, u);
    for (int k = 0; k < 3; ++k) {
      const double dz_before = y.dz, rate_before = y.*rate[axis - 1];
      y.dz += ts * ((u_a[0] + deficit[0]) / m - g);
      y.*rate[axis - 1] += ts * (u_a[axis] + deficit[axis]) / inertia[axis - 1];
      if (k > 0) {
        // Compensated: the plant accelerates as the nominal model does under U.
        EXPECT_NEAR((y.dz - dz_before) / ts, u[0] / m - g, 1e-9) << "axis " << axis;
        EXPECT_NEAR((y.*rate[axis - 1] - rate_before) / ts, u[axis] / inertia[axis - 1], 1e-9) << "axis " << axis;
      }
      u_a = fp.step(s, y, u);
      EXPECT_NEAR(s.deficit[0], deficit[0], 1e-9) << "axis " << axis;
      EXPECT_NEAR(s.deficit[axis], deficit[axis], 1e-9) << "axis " << axis;
    }
  }
}

TEST(FaultProcessor, NonFiniteMeasurementIsRefusedAndThePeriodAfterReprimes) {
  control::FaultProcessor<double> fp;
  ASSERT_TRUE(fp.configure(nominal_config(0.1)));
  control::Measurement<double> y{};
  const std::array<double, 4> u = {kNominal.mass * kNominal.gravity, 0.0, 0.0, 0.0};
  auto s = fp.initial_state(y, u);
  control::Measurement<double> bad = y;
  bad.dz = std::nan("");
  const auto passed = fp.step(s, bad, u);
  for (int j = 0; j < 4; ++j) EXPECT_EQ(passed[j], u[j]);
  EXPECT_FALSE(s.primed);
  y.dz = 5.0;  // a jump that would read as a huge acceleration if differenced
  fp.step(s, y, u);
  EXPECT_EQ(s.deficit[0], 0.0);  // re-primed, not estimated
  EXPECT_TRUE(s.primed);
}

TEST(FaultProcessor, EstimateConvergesToTheAnalyticDeficitOfAWeakRotorInTheClosedLoop) {
  // Noise-free hover; rotor 1 at alpha = 0.8 from t = 2 s. In a settled state the deficit is
  // U' - Ubar = P_A (P - I) w^2 (3.6), i.e. for rotor 1 with Delta = (alpha - 1) w1^2:
  // (b Delta, b l Delta, -b l Delta, -d Delta). The filtered estimate equals U - U_A.
  simulation::Scenario s = hover(30.0);
  s.faults.add({1, 0.8, 2.0});
  s.fault_processor.enabled = true;
  const simulation::PreparedScenario p = simulation::prepare_scenario(s, kNominal);
  const auto cascade = make_ladrc_cascade(kNominal, config::hand_picked_gains().ladrc);
  CommandRecorder rec;
  const simulation::RolloutMetrics m = simulation::fly(p, cascade, rec);
  ASSERT_FALSE(m.diverged);
  ASSERT_EQ(rec.alpha[0], 0.8);
  const double b = kNominal.thrust_coeff, l = kNominal.arm_length, d = kNominal.torque_coeff;
  const double delta = (0.8 - 1.0) * rec.w[0] * rec.w[0];
  const std::array<double, 4> expected = {b * delta, b * l * delta, -b * l * delta, -d * delta};
  for (int j = 0; j < 4; ++j) {
    const double estimate = rec.u[j] - rec.u_a[j];
    EXPECT_NEAR(estimate, expected[j], 1e-6 * std::abs(expected[j])) << "axis " << j;
  }
  // The figure itself: compensated, rotor 1 spins at w1^2 = w_hover^2 / alpha, so the thrust
  // deficit is (1 - alpha) / alpha of a rotor's hover thrust, 0.25 m g / 4 = 1.06 N.
  EXPECT_NEAR(expected[0], -0.25 * kNominal.mass * kNominal.gravity / 4.0, 0.01);
}

TEST(FaultProcessor, NoFaultNoNoiseLeavesTheCommandsUnchangedOnceSettled) {
  // paper_hover_noise without its noise: a 2 m, -2 m, 1 m step from rest, then hover. During
  // the manoeuvre the processor corrects the model's discretisation residual (and the
  // gyroscopic term it omits); once settled it must pass U through to 1e-9.
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_hover_noise.json"));
  loaded.scenario.noise.level = 0.0;
  loaded.scenario.fault_processor.enabled = true;
  const simulation::PreparedScenario p = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  CommandRecorder ladrc, pid;
  ladrc.t_from = pid.t_from = 15.0;
  simulation::fly(p, make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc), ladrc);
  simulation::fly(p, make_pid_cascade(loaded.plant, config::hand_picked_gains().pid), pid);
  EXPECT_LT(ladrc.worst_difference, 1e-9);
  EXPECT_LT(pid.worst_difference, 1e-9);
}

void expect_identical(const simulation::RolloutMetrics& a, const simulation::RolloutMetrics& b) {
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics &x = a.channels[c], &y = b.channels[c];
    EXPECT_EQ(x.iae, y.iae) << simulation::kChannelNames[c];
    EXPECT_EQ(x.ise, y.ise) << simulation::kChannelNames[c];
    EXPECT_EQ(x.itae, y.itae) << simulation::kChannelNames[c];
    EXPECT_EQ(x.itse, y.itse) << simulation::kChannelNames[c];
    EXPECT_EQ(x.max_abs_error, y.max_abs_error) << simulation::kChannelNames[c];
    EXPECT_EQ(x.rms_error, y.rms_error) << simulation::kChannelNames[c];
  }
  EXPECT_EQ(a.effort, b.effort);
  EXPECT_EQ(a.saturation_fraction, b.saturation_fraction);
  EXPECT_EQ(a.rotor_rate_rms, b.rotor_rate_rms);
  EXPECT_EQ(a.max_rotor_step, b.max_rotor_step);
  EXPECT_EQ(a.max_abs_phi, b.max_abs_phi);
  EXPECT_EQ(a.max_abs_theta, b.max_abs_theta);
  EXPECT_EQ(a.tilt_excess, b.tilt_excess);
  EXPECT_EQ(a.diverged, b.diverged);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(FaultProcessor, SwitchedOffRestoresPlainControlBitForBit) {
  // The shipped fault scenario has no "fault_processor" key. Off via the key, via
  // set_fault_processor on a prepared scenario, or never mentioned: the same flight, to the bit,
  // and the mixer gets exactly the cascade's commands.
  const config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_rotor_fault.json"));
  ASSERT_FALSE(loaded.scenario.fault_processor.enabled);
  const auto cascade = make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc);
  const auto pid = make_pid_cascade(loaded.plant, config::hand_picked_gains().pid);
  const simulation::PreparedScenario plain = simulation::prepare_scenario(loaded.scenario, loaded.plant);

  simulation::Scenario keyed = loaded.scenario;
  keyed.fault_processor = {false, 0.3};
  const simulation::PreparedScenario off_by_key = simulation::prepare_scenario(keyed, loaded.plant);
  simulation::PreparedScenario switched = plain;
  simulation::set_fault_processor(switched, {true, 0.1});
  const simulation::RolloutMetrics on = simulation::fly(switched, cascade);
  simulation::set_fault_processor(switched, {false, 0.1});

  CommandRecorder rec;
  const simulation::RolloutMetrics reference = simulation::fly(plain, cascade);
  expect_identical(reference, simulation::fly(off_by_key, cascade));
  expect_identical(reference, simulation::fly(switched, cascade, rec));
  expect_identical(simulation::fly(plain, pid), simulation::fly(switched, pid));
  EXPECT_EQ(rec.worst_difference, 0.0);
  EXPECT_NE(on.effort, reference.effort);  // and on is a different flight
}

TEST(FaultProcessor, NoiseEffectIsBoundedByTheFilteredDifferentiator) {
  // paper_rotor_fault, 5 % noise: sigma 0.05 m/s on dz (rates are clean). The thrust
  // correction before the fault is the filtered derivative of that noise, sd ~ m sigma / tau
  // = 0.87 N at tau = 0.1 s (5 % of the hover thrust); the torque corrections stay below
  // 0.01 N m (0.3 % of the 3.8 N m limit), and the position error before the fault is within
  // 5 % of the flight without the processor.
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_rotor_fault.json"));
  const auto cascade = make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc);
  const simulation::PreparedScenario off = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  loaded.scenario.fault_processor = {true, 0.1};
  const simulation::PreparedScenario on = simulation::prepare_scenario(loaded.scenario, loaded.plant);

  simulation::TraceRecorder trace_on(on, on.steps, false);
  const simulation::RolloutMetrics m_on = simulation::fly(on, cascade, trace_on);
  const simulation::RolloutMetrics m_off = simulation::fly(off, cascade);
  ASSERT_FALSE(m_on.diverged);
  const auto& cols = trace_on.columns();
  const auto col = [&](const char* name) { return int(std::find(cols.begin(), cols.end(), name) - cols.begin()); };
  const int it = col("t");
  double sum = 0.0, sq = 0.0, worst_torque = 0.0;
  int n = 0;
  const auto& v = trace_on.values();
  for (int r = 0; r < trace_on.rows(); ++r) {
    const double* row = &v[std::size_t(r) * cols.size()];
    if (row[it] < 10.0 || row[it] >= 20.0) continue;
    const double d = row[col("U1")] - row[col("Uc1")];
    sum += d;
    sq += d * d;
    ++n;
    for (const char* j : {"2", "3", "4"}) {
      worst_torque = std::max(
          worst_torque, std::abs(row[col((std::string("U") + j).c_str())] - row[col((std::string("Uc") + j).c_str())]));
    }
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  const double predicted = kNominal.mass * 0.05 / 0.1;
  EXPECT_NEAR(sd, predicted, 0.2 * predicted);
  EXPECT_LT(worst_torque, 0.01);
  for (const simulation::Channel c : {simulation::Channel::kX, simulation::Channel::kY, simulation::Channel::kZ}) {
    const int i = static_cast<int>(c);
    EXPECT_NEAR(m_on.channels[i].rms_error, m_off.channels[i].rms_error, 0.05 * m_off.channels[i].rms_error)
        << simulation::kChannelNames[i];
  }
}

TEST(FaultProcessor, HalvesThePeakDeviationOfTheNoiseFreeRotorFault) {
  // paper_rotor_fault without noise (the fault alone): the processor at tau = 0.1 s brings the
  // peak position error after the fault from 29 mm to 15 mm with LADRC, and PID's from 234 mm
  // to under 30 mm (docs/fault_tolerance.md).
  config::LoadedScenario loaded =
      config::load_scenario(testing::source_path("configs/scenarios/paper_rotor_fault.json"));
  loaded.scenario.noise.level = 0.0;
  const simulation::PreparedScenario off = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  loaded.scenario.fault_processor = {true, 0.1};
  const simulation::PreparedScenario on = simulation::prepare_scenario(loaded.scenario, loaded.plant);
  const auto peak_after_fault = [&](const simulation::PreparedScenario& p, const auto& controller) {
    PeakPositionError peak;
    peak.t_from = 20.0;
    simulation::fly(p, controller, peak);
    return peak.worst;
  };
  const auto ladrc = make_ladrc_cascade(loaded.plant, config::hand_picked_gains().ladrc);
  const auto pid = make_pid_cascade(loaded.plant, config::hand_picked_gains().pid);
  const double ladrc_off = peak_after_fault(off, ladrc), ladrc_on = peak_after_fault(on, ladrc);
  const double pid_off = peak_after_fault(off, pid), pid_on = peak_after_fault(on, pid);
  EXPECT_LT(ladrc_on, 0.6 * ladrc_off) << ladrc_on << " vs " << ladrc_off;
  EXPECT_LT(pid_on, 0.15 * pid_off) << pid_on << " vs " << pid_off;
}

}  // namespace
}  // namespace ladrc::objectives

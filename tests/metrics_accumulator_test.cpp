// Step-response figures on signals whose rise, settling and overshoot are known in closed
// form, and the flight-wide figures (rotor-speed steps, attitude beyond the tilt limit) on
// scripted periods, fed sample by sample as a rollout would.

#include "simulation/metrics_accumulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace ladrc::objectives {
namespace {

constexpr double kTs = 0.001;

simulation::RolloutMetrics run(const std::function<double(double)>& response, double duration) {
  simulation::Scenario s;
  s.duration = duration;
  std::array<std::vector<simulation::StepEvent>, simulation::kChannelCount> events;
  const int z = static_cast<int>(simulation::Channel::kZ);
  events[z].push_back({0.0, 0.0, 1.0});
  simulation::MetricsAccumulator acc(s, events, {kTs, 600.0, 0.5});
  const double w[4] = {600.0, 600.0, 600.0, 600.0};
  const int steps = static_cast<int>(std::lround(duration / kTs));
  for (int k = 0; k < steps; ++k) {
    const double t = k * kTs;
    simulation::ChannelValues r{}, y{};
    r[z] = 1.0;
    y[z] = response(t);
    acc.add(t, r, y, w, false);
  }
  return acc.finish();
}

TEST(MetricsAccumulator, FirstOrderStepHasAnalyticRiseAndSettling) {
  const double tau = 0.5;
  const simulation::RolloutMetrics m = run([&](double t) { return 1.0 - std::exp(-t / tau); }, 10.0);
  const simulation::ChannelMetrics& z = m.channels[static_cast<int>(simulation::Channel::kZ)];
  EXPECT_NEAR(z.rise_time, tau * std::log(9.0), 2 * kTs);       // 10 % to 90 %
  EXPECT_NEAR(z.settling_time, tau * std::log(50.0), 2 * kTs);  // into the 2 % band
  EXPECT_EQ(z.overshoot_percent, 0.0);
  EXPECT_TRUE(z.settled);
  // IAE of e = exp(-t/tau) is tau; ITAE is tau^2 (rectangle rule, error O(Ts)).
  EXPECT_NEAR(z.iae, tau, 1e-3);
  EXPECT_NEAR(z.itae, tau * tau, 1e-3);
  EXPECT_NEAR(z.ise, tau / 2, 1e-3);
}

TEST(MetricsAccumulator, UnderdampedStepHasTheTextbookOvershoot) {
  const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1 - zeta * zeta);
  const simulation::RolloutMetrics m = run(
      [&](double t) {
        return 1.0 -
               std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
      },
      10.0);
  const double expected = 100.0 * std::exp(-zeta * std::numbers::pi / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(m.channels[static_cast<int>(simulation::Channel::kZ)].overshoot_percent, expected, 0.01);
}

TEST(MetricsAccumulator, StepThatNeverSettlesIsReportedUnsettled) {
  const simulation::RolloutMetrics m = run([](double t) { return 0.5 * t / 10.0; }, 10.0);
  const simulation::ChannelMetrics& z = m.channels[static_cast<int>(simulation::Channel::kZ)];
  EXPECT_FALSE(z.settled);
  EXPECT_TRUE(std::isnan(z.settling_time));
  EXPECT_TRUE(std::isnan(z.rise_time));  // never reached 90 %
}

// A flight fed period by period: rotor speeds and true attitude of each period, nothing tracked.
struct Period {
  std::array<double, 4> w;
  double phi = 0.0, theta = 0.0;
};

simulation::RolloutMetrics fly_periods(const std::vector<Period>& periods, double ts, double tilt_limit) {
  simulation::Scenario s;
  const std::array<std::vector<simulation::StepEvent>, simulation::kChannelCount> events;
  simulation::MetricsAccumulator acc(s, events, {ts, 500.0, tilt_limit});
  for (std::size_t k = 0; k < periods.size(); ++k) {
    simulation::ChannelValues r{}, y{};
    y[static_cast<int>(simulation::Channel::kPhi)] = periods[k].phi;
    y[static_cast<int>(simulation::Channel::kTheta)] = periods[k].theta;
    acc.add(static_cast<double>(k) * ts, r, y, periods[k].w.data(), false);
  }
  return acc.finish();
}

TEST(MetricsAccumulator, RotorStepsAreTheRmsAndMaxOfThePeriodToPeriodChangesFromTheSecondPeriodOn) {
  // Changes (second period on): (+100, 0, 0, -300) and (0, +200, 0, 0); the first period's
  // distance from hover (500) is not a change. Sum of squares 1e4 + 9e4 + 4e4 = 1.4e5 over
  // 2 x 4 changes: RMS sqrt(17500); the largest |change| is the -300.
  const simulation::RolloutMetrics m = fly_periods(
      {{{800.0, 400.0, 500.0, 900.0}}, {{900.0, 400.0, 500.0, 600.0}}, {{900.0, 600.0, 500.0, 600.0}}}, 0.01, 0.5);
  EXPECT_DOUBLE_EQ(m.rotor_rate_rms, std::sqrt(17500.0));
  EXPECT_EQ(m.max_rotor_step, 300.0);
  EXPECT_EQ(m.hover_rotor_speed, 500.0);
}

TEST(MetricsAccumulator, RotorStepsSplitByCommandAxisIntoPartsWhoseSquaresAddUpToTheWholeRms) {
  // Changes (+100, 0, 0, -300) and (0, +200, 0, 0): per axis a_k = sum_i sign_ki step_i / 4,
  // signs of the inverse mixer (thrust ++++, roll +--+, pitch --++, yaw -+-+):
  //   first:  thrust -50, roll -50, pitch -100, yaw -100; second: 50, -50, -50, 50.
  const simulation::RolloutMetrics m = fly_periods(
      {{{800.0, 400.0, 500.0, 900.0}}, {{900.0, 400.0, 500.0, 600.0}}, {{900.0, 600.0, 500.0, 600.0}}}, 0.01, 0.5);
  const std::array<double, 4> expected{std::sqrt(2500.0), std::sqrt(2500.0), std::sqrt(6250.0), std::sqrt(6250.0)};
  double squares = 0.0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(m.rotor_rate_rms_by_axis[k], expected[k]) << simulation::kCommandAxisNames[k].name;
    squares += m.rotor_rate_rms_by_axis[k] * m.rotor_rate_rms_by_axis[k];
  }
  EXPECT_DOUBLE_EQ(std::sqrt(squares), m.rotor_rate_rms);
}

TEST(MetricsAccumulator, ACollectiveChangeIsAllThrustAndADifferentialOneAllItsAxis) {
  const simulation::RolloutMetrics collective =
      fly_periods({{{500.0, 500.0, 500.0, 500.0}}, {{520.0, 520.0, 520.0, 520.0}}}, 0.01, 0.5);
  EXPECT_EQ(collective.rotor_rate_rms_by_axis, (std::array<double, 4>{20.0, 0.0, 0.0, 0.0}));
  // Rotors 1 and 4 up, 2 and 3 down: a roll command (control/mixer.hpp).
  const simulation::RolloutMetrics roll =
      fly_periods({{{500.0, 500.0, 500.0, 500.0}}, {{510.0, 490.0, 490.0, 510.0}}}, 0.01, 0.5);
  EXPECT_EQ(roll.rotor_rate_rms_by_axis, (std::array<double, 4>{0.0, 10.0, 0.0, 0.0}));
}

TEST(MetricsAccumulator, RotorStepsAreZeroForASinglePeriodAndForHeldSpeeds) {
  EXPECT_EQ(fly_periods({{{0.0, 700.0, 0.0, 700.0}}}, 0.01, 0.5).rotor_rate_rms, 0.0);
  const simulation::RolloutMetrics held =
      fly_periods(std::vector<Period>(50, Period{{300.0, 700.0, 0.0, 700.0}}), 0.01, 0.5);
  EXPECT_EQ(held.rotor_rate_rms, 0.0);
  EXPECT_EQ(held.max_rotor_step, 0.0);
}

TEST(MetricsAccumulator, TiltExcessIntegratesBothAnglesBeyondTheLimitOverTheTimeHeldThere) {
  // 100 periods of 0.01 s: theta at -0.7 for the first 40 (0.2 rad beyond L = 0.5 for 0.4 s:
  // 0.08 rad s), phi at 0.6 for the last 30 (0.1 rad for 0.3 s: 0.03 rad s), both within the
  // limit in between. Tolerance: the rounding of the 70 sums.
  std::vector<Period> periods(100, Period{{500.0, 500.0, 500.0, 500.0}, 0.3, -0.2});
  for (int k = 0; k < 40; ++k) periods[static_cast<std::size_t>(k)].theta = -0.7;
  for (int k = 70; k < 100; ++k) periods[static_cast<std::size_t>(k)].phi = 0.6;
  const simulation::RolloutMetrics m = fly_periods(periods, 0.01, 0.5);
  EXPECT_NEAR(m.tilt_excess, 0.08 + 0.03, 1e-14);
  EXPECT_EQ(m.max_abs_phi, 0.6);
  EXPECT_EQ(m.max_abs_theta, 0.7);
  EXPECT_EQ(m.tilt_limit, 0.5);
}

TEST(MetricsAccumulator, TiltExcessIsZeroWithinTheLimit) {
  const simulation::RolloutMetrics m =
      fly_periods(std::vector<Period>(20, Period{{500.0, 500.0, 500.0, 500.0}, -0.5, 0.49}), 0.01, 0.5);
  EXPECT_EQ(m.tilt_excess, 0.0);
  EXPECT_EQ(m.max_abs_phi, 0.5);
  EXPECT_EQ(m.max_abs_theta, 0.49);
}

}  // namespace
}  // namespace ladrc::objectives

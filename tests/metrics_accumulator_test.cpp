// Step-response figures on signals whose rise, settling and overshoot are known in closed
// form, fed sample by sample as a rollout would.

#include "simulation/metrics_accumulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ladrc::objectives {
namespace {

constexpr double kTs = 0.001;

simulation::RolloutMetrics run(const std::function<double(double)>& response, double duration) {
  simulation::Scenario s;
  s.duration = duration;
  std::array<std::vector<simulation::StepEvent>, simulation::kChannelCount> events;
  const int z = static_cast<int>(simulation::Channel::kZ);
  events[z].push_back({0.0, 0.0, 1.0});
  simulation::MetricsAccumulator acc(s, events, kTs, 600.0);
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

}  // namespace
}  // namespace ladrc::objectives

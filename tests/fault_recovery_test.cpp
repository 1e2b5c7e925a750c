// Fault recovery figures (simulation/fault_recovery.hpp) on an error record built by hand.

#include "simulation/fault_recovery.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ladrc::app {
namespace {

// Feeds one period into the recorder through a PeriodRecord with a chosen z error.
void add(simulation::PositionErrorRecorder& rec, int k, double ts, double z_error) {
  plant::StateVector x = plant::StateVector::Zero();
  control::Measurement<double> y{};
  simulation::ChannelValues r{};
  r[static_cast<int>(simulation::Channel::kZ)] = z_error;
  control::CascadeCommand<double> cmd{};
  plant::RotorVector w, a;
  const int state = 0;
  const std::array<double, 4> u{};
  rec.record(simulation::PeriodRecord<int>{k, k * ts, x, y, r, cmd, w, a, state, u, w});
}

TEST(FaultRecovery, BandPeakRecoveryAndSteadyErrorOfAHandMadeRecord) {
  const double ts = 0.1, fault = 10.0, duration = 20.0;
  simulation::PositionErrorRecorder rec(200, false);
  for (int k = 0; k < 200; ++k) {
    const double t = k * ts;
    double e = 0.01 * (k % 2);                         // pre-fault band 0.01
    if (t >= fault) e = 0.5 * std::exp(-(t - fault));  // decays below 0.01 after ln 50 = 3.91 s
    if (t >= 15.0) e = 0.002;
    add(rec, k, ts, e);
  }
  const simulation::FaultRecovery f = simulation::analyse_fault_recovery(rec, fault, duration, ts, 5.0);
  EXPECT_NEAR(f.band, 0.01, 1e-15);
  EXPECT_NEAR(f.pre_fault_mean, 0.005, 1e-12);
  EXPECT_NEAR(f.peak, 0.5, 1e-12);
  EXPECT_NEAR(f.peak_after, 0.0, 1e-12);
  ASSERT_TRUE(f.recovered);
  EXPECT_NEAR(f.recovery_time, 4.0, 1e-9);  // last outside at 13.9 s, plus one period
  ASSERT_TRUE(f.complete);
  EXPECT_NEAR(f.steady_error, 0.002, 1e-15);  // the last 5 s
  EXPECT_GT(f.rms_after, f.rms_before);
}

TEST(FaultRecovery, EndingOutsideTheBandIsNotRecovered) {
  const double ts = 0.1;
  simulation::PositionErrorRecorder rec(100, false);
  for (int k = 0; k < 100; ++k) add(rec, k, ts, k * ts < 5.0 ? 0.01 : 0.1);
  const simulation::FaultRecovery f = simulation::analyse_fault_recovery(rec, 5.0, 10.0, ts, 2.0);
  EXPECT_FALSE(f.recovered);
  EXPECT_TRUE(std::isnan(f.recovery_time));
  EXPECT_NEAR(f.steady_error, 0.1, 1e-12);
}

}  // namespace
}  // namespace ladrc::app

#include "simulation/reference_signal.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>

namespace ladrc::objectives {
namespace {

TEST(ReferenceSignal, LevelStepsHoldTheirValueFromTheirTime) {
  simulation::ReferenceSignal r;
  r.initial = 1.0;
  r.steps = {{2.0, 3.0}, {5.0, -1.0}};
  EXPECT_EQ(r.value(1.99), 1.0);
  EXPECT_EQ(r.value(2.0), 3.0);
  EXPECT_EQ(r.value(7.0), -1.0);
  const auto events = r.step_events(10.0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].from, 1.0);
  EXPECT_EQ(events[0].to, 3.0);
  EXPECT_EQ(events[1].time, 5.0);
}

// The level of the scan the lookup replaced: the last step at or before t.
double scanned_level(const simulation::ReferenceSignal& r, double t) {
  double current = r.initial;
  for (const simulation::LevelStep& s : r.steps) {
    if (t < s.time) break;
    current = s.value;
  }
  return current;
}

TEST(ReferenceSignal, LookupGivesTheScansValueToTheBitIncludingRepeatedTimes) {
  simulation::ReferenceSignal r;
  r.initial = 0.25;
  for (int i = 0; i < 300; ++i) r.steps.push_back({0.1 * (i / 3), std::sin(i)});  // three steps per time
  for (int k = -10; k < 1200; ++k) {
    const double t = k * 0.0333;
    const double expected = scanned_level(r, t), got = r.value(t);
    EXPECT_EQ(std::memcmp(&expected, &got, sizeof(double)), 0) << t;
  }
  EXPECT_EQ(r.value(std::nan("")), scanned_level(r, std::nan("")));
}

TEST(ReferenceSignal, StepsAreLookedUpInTimeLinearInTheirNumber) {
  // 200 000 steps once took 26 s to prepare against 1.2 s for 20 000: a scan per period.
  const auto seconds_for = [](int steps) {
    simulation::ReferenceSignal r;
    for (int i = 0; i < steps; ++i) r.steps.push_back({i * 1e-3, static_cast<double>(i % 7)});
    const auto start = std::chrono::steady_clock::now();
    double sum = 0.0;
    for (int k = 0; k < 100000; ++k) sum += r.value(k * 2e-3);
    sum += static_cast<double>(r.step_events(200.0).size());
    EXPECT_GT(sum, 0.0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double small = seconds_for(20000), large = seconds_for(200000);
  EXPECT_LT(large, 1.0);
  EXPECT_LT(large, 30.0 * small + 0.05) << small << " s for 20 000 steps, " << large << " s for 200 000";
}

TEST(ReferenceSignal, RectangularWaveHasItsEdgesAndCycles) {
  simulation::ReferenceSignal r;
  r.has_wave = true;
  r.wave = {3.0, 0.2, 6.0, 0.5, 1};
  EXPECT_EQ(r.value(2.9), 0.0);
  EXPECT_EQ(r.value(3.0), 0.2);
  EXPECT_EQ(r.value(5.99), 0.2);
  EXPECT_EQ(r.value(6.0), 0.0);
  EXPECT_EQ(r.value(9.5), 0.0);  // one cycle only
  const auto events = r.step_events(15.0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].time, 3.0);
  EXPECT_EQ(events[1].time, 6.0);
  EXPECT_EQ(events[1].to, 0.0);
}

TEST(ReferenceSignal, SineGivesTheEllipseOfThePaper) {
  simulation::ReferenceSignal y;
  y.has_sine = true;
  y.sine = {6.0, 0.5, std::acos(0.0)};
  EXPECT_NEAR(y.value(1.3), 6.0 * std::cos(0.5 * 1.3), 1e-12);
  EXPECT_TRUE(y.step_events(20.0).empty());
}

TEST(ReferenceSignal, ValidateNamesTheField) {
  simulation::ReferenceSignal r;
  r.has_wave = true;
  r.wave.period = -1.0;
  const auto errors = r.validate("references/phi");
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors[0].find("references/phi/rectangular/period"), std::string::npos);
}

}  // namespace
}  // namespace ladrc::objectives

#include "simulation/reference_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

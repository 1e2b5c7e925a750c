// Rotor faults: the effectiveness schedule and its validation.

#include "plant/rotor_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace ladrc::plant {
namespace {

TEST(RotorFaultSchedule, EffectivenessSwitchesAtTheFaultTime) {
  RotorFaultSchedule faults;
  faults.add({1, 0.8, 20.0});
  EXPECT_EQ(faults.effectiveness(19.99)[0], 1.0);
  EXPECT_EQ(faults.effectiveness(20.0)[0], 0.8);
  EXPECT_EQ(faults.effectiveness(25.0)[1], 1.0);
}

TEST(RotorFaultSchedule, ValidateNamesTheBadField) {
  RotorFaultSchedule faults;
  faults.add({5, 0.8, 1.0});
  faults.add({2, 1.5, 1.0});
  testing::expect_messages_name(faults.validate(), {"rotor", "alpha"});
}

}  // namespace
}  // namespace ladrc::plant

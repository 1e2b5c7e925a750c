// Rotor faults: the effectiveness schedule and its validation.

#include "plant/rotor_faults.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  const auto errors = faults.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("rotor"), std::string::npos);
  EXPECT_NE(errors[1].find("alpha"), std::string::npos);
}

}  // namespace
}  // namespace ladrc::plant

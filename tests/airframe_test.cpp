// The controller's nominal airframe: the actuator limits it gives every cascade.

#include "control/airframe.hpp"

#include <gtest/gtest.h>

#include "table1_constants.hpp"

namespace ladrc::control {
namespace {

using namespace ladrc::testing::table1;

TEST(CascadeLimits, AirframeLimitsAreTheMixerMaxima) {
  const auto lim = airframe<double>().limits();
  const double w2 = kWMax * kWMax;
  EXPECT_DOUBLE_EQ(lim.thrust_max, 4 * kCt * w2);
  EXPECT_DOUBLE_EQ(lim.roll_torque_max, 2 * kCt * kArm * w2);
  EXPECT_DOUBLE_EQ(lim.pitch_torque_max, 2 * kCt * kArm * w2);
  EXPECT_DOUBLE_EQ(lim.yaw_torque_max, 2 * kCm * w2);
  EXPECT_TRUE(lim.valid());
  EXPECT_FALSE(CascadeLimits<double>{}.valid());  // actuator maxima have no default
}

}  // namespace
}  // namespace ladrc::control

// The controller's nominal airframe: the actuator limits it gives every cascade.

#include "control/airframe.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// The shapes of a generated gains.hpp's Airframe before and after the idle speed was added
// (tuning/tune_outputs.cpp), in another namespace as a generated header's would be.
struct HeaderAirframeWithoutIdle {
  double mass, gravity, arm_length, thrust_coeff, torque_coeff, inertia_x, inertia_y, inertia_z, rotor_speed_max;
};
struct HeaderAirframeWithIdle {
  double mass, gravity, arm_length, thrust_coeff, torque_coeff, inertia_x, inertia_y, inertia_z, rotor_speed_max;
  double rotor_speed_min, rotor_inertia, motor_time_constant, rotor_accel_max;
  int measurement_delay;
};

TEST(Airframe, FromAcceptsAnOldHeaderWithoutIdleAsNoIdleAndANewOneWithItsIdle) {
  constexpr HeaderAirframeWithoutIdle old_header{kMass, kG, kArm, kCt, kCm, kJx, kJy, kJz, kWMax};
  constexpr Airframe<double> from_old = Airframe<double>::from(old_header);
  static_assert(from_old.rotor_speed_min == 0.0, "an old header has no idle");
  EXPECT_EQ(from_old.rotor_speed_max, kWMax);
  EXPECT_EQ(from_old.mixer().rotor_speed_min, 0.0);
  EXPECT_TRUE(from_old.valid());
  const HeaderAirframeWithIdle new_header{kMass, kG, kArm, kCt, kCm, kJx, kJy, kJz, kWMax, 250.0, 6e-5, 0.03, 0.0, 2};
  const Airframe<float> from_new = Airframe<float>::from(new_header);
  EXPECT_EQ(from_new.rotor_speed_min, 250.0f);
  EXPECT_EQ(from_new.mixer().rotor_speed_min, 250.0f);
  EXPECT_TRUE(from_new.valid());
}

TEST(Airframe, IdleAtOrAboveWmaxOrNegativeIsInvalid) {
  Airframe<double> a = airframe<double>();
  ASSERT_TRUE(a.valid());
  for (const double idle : {-1.0, kWMax, 2 * kWMax, std::nan("")}) {
    a.rotor_speed_min = idle;
    EXPECT_FALSE(a.valid()) << idle;
  }
}

}  // namespace
}  // namespace ladrc::control

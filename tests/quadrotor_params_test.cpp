// The plant parameters: defaults and validation.

#include "plant/quadrotor_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace ladrc::plant {
namespace {

TEST(QuadrotorParams, DefaultRotorLimitIsTwiceHoverThrust) {
  const QuadrotorParams p;
  EXPECT_NEAR(p.max_rotor_speed() * p.max_rotor_speed(), 2.0 * p.hover_rotor_speed() * p.hover_rotor_speed(), 1e-6);
  EXPECT_TRUE(p.validate().empty());
  QuadrotorParams bad;
  bad.mass = -1.0;
  bad.substeps = 0;
  testing::expect_messages_name(bad.validate(), {"mass", "substeps"});
}

TEST(QuadrotorParams, RealismKeysAreOffByDefaultAndEachBadValueIsNamedWithItsRule) {
  const QuadrotorParams p;
  EXPECT_EQ(p.motor_time_constant, 0.0);
  EXPECT_EQ(p.rotor_accel_max, 0.0);
  EXPECT_EQ(p.measurement_delay, 0);
  EXPECT_EQ(p.rotor_speed_min, 0.0);
  QuadrotorParams bad;
  bad.motor_time_constant = -0.01;
  bad.rotor_speed_min = std::nan("");
  bad.measurement_delay = kMaxMeasurementDelay + 1;
  const std::vector<std::string> errors = bad.validate();
  testing::expect_messages_name(errors, {"motor_time_constant", "rotor_speed_min", "measurement_delay"});
  EXPECT_NE(errors[0].find("must be 0 (rotors follow their command at once) or a positive finite number, got -0.01"),
            std::string::npos)
      << errors[0];
  EXPECT_NE(errors[2].find("must be an integer in [0, 16] control periods, got 17"), std::string::npos) << errors[2];
}

TEST(QuadrotorParams, AccelerationLimitNeedsAMotorTimeConstant) {
  QuadrotorParams p;
  p.rotor_accel_max = 5000.0;
  const std::vector<std::string> errors = p.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(
      errors[0].find("rotor_accel_max: limits a lagging rotor's acceleration, so it needs motor_time_constant > 0"),
      std::string::npos)
      << errors[0];
  p.motor_time_constant = 0.03;
  EXPECT_TRUE(p.validate().empty());
}

// Explicit RK4 on the rotor lag multiplies the gap to the command by R(z) = 1 - z + z^2/2 -
// z^3/6 + z^4/24 per step, z = h/tau: above z = 2.785 R > 1 and the rotors run away from
// their commands (tau = 3 ms at the paper's 10 ms: R = 2.2, negative rotor speeds in two
// periods, "DIVERGED: spin"), and already at z = 2 R is 0.33 where e^-z is 0.14. A time
// constant below the RK4 step must be refused, naming the substeps that integrate it.
TEST(QuadrotorParams, MotorTimeConstantBelowTheRk4StepIsRefusedNamingTheSubstepsThatIntegrateIt) {
  QuadrotorParams p;  // Ts = 0.01 s, one RK4 step a period
  p.motor_time_constant = 0.003;
  const std::vector<std::string> errors = p.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("motor_time_constant: must be at least the RK4 step sample_time/substeps = 0.01 s"),
            std::string::npos)
      << errors[0];
  EXPECT_NE(errors[0].find("substeps 4 or more"), std::string::npos) << errors[0];  // ceil(0.01 / 0.003)
  p.substeps = 4;
  EXPECT_TRUE(p.validate().empty());
  p.substeps = 1;
  p.motor_time_constant = p.sample_time;  // z = 1: within RK4's bound, as the plant tests fly it
  EXPECT_TRUE(p.validate().empty());
  p.motor_time_constant = 1e-6;  // more substeps than the 1000 allowed would be needed
  const std::vector<std::string> fast = p.validate();
  ASSERT_EQ(fast.size(), 1u);
  EXPECT_NE(fast[0].find("substeps (at most 1000) cannot, so at least sample_time/1000 = 1e-05 s, got 1e-06"),
            std::string::npos)
      << fast[0];
}

TEST(QuadrotorParams, IdleAtOrAboveHoverIsRefusedBecauseTheAircraftCouldNotDescend) {
  QuadrotorParams p;
  p.rotor_speed_min = p.hover_rotor_speed();
  const std::vector<std::string> errors = p.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("rotor_speed_min: must be below the hover speed"), std::string::npos) << errors[0];
  p.rotor_speed_min = 0.9 * p.hover_rotor_speed();
  EXPECT_TRUE(p.validate().empty());
  EXPECT_EQ(p.airframe().rotor_speed_min, p.rotor_speed_min);
  EXPECT_EQ(p.airframe().mixer().rotor_speed_min, p.rotor_speed_min);
}

TEST(QuadrotorParams, SampleTimeLongerThanASecondIsRefused) {
  QuadrotorParams p;
  p.sample_time = 1.0;
  EXPECT_TRUE(p.validate().empty());
  p.sample_time = 1.5;
  const std::vector<std::string> errors = p.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("sample_time: must be at most 1 s"), std::string::npos) << errors[0];
}

}  // namespace
}  // namespace ladrc::plant

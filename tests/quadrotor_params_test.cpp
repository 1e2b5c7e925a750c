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

}  // namespace
}  // namespace ladrc::plant

// The plant parameters: defaults and validation.

#include "plant/quadrotor_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ladrc::plant {
namespace {

TEST(QuadrotorParams, DefaultRotorLimitIsTwiceHoverThrust) {
  const QuadrotorParams p;
  EXPECT_NEAR(p.max_rotor_speed() * p.max_rotor_speed(), 2.0 * p.hover_rotor_speed() * p.hover_rotor_speed(), 1e-6);
  EXPECT_TRUE(p.validate().empty());
  QuadrotorParams bad;
  bad.mass = -1.0;
  bad.substeps = 0;
  const auto errors = bad.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("mass"), std::string::npos);
  EXPECT_NE(errors[1].find("substeps"), std::string::npos);
}

}  // namespace
}  // namespace ladrc::plant

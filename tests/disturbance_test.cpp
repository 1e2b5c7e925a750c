#include "plant/disturbance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "plant/rotor_faults.hpp"

namespace ladrc::plant {
namespace {

TEST(Disturbances, EachKindHasItsShapeInTime) {
  using K = DisturbanceKind;
  const DisturbanceComponent constant{DisturbanceChannel::kYaw, K::kConstant, 0.5};
  const DisturbanceComponent step{DisturbanceChannel::kYaw, K::kStep, 2.0, 1.0};
  const DisturbanceComponent pulse{DisturbanceChannel::kYaw, K::kPulse, 3.0, 1.0, 0.5};
  const DisturbanceComponent sine{DisturbanceChannel::kYaw, K::kSine, 1.5, 2.0, 0.0, 4.0, 0.25};
  EXPECT_EQ(Disturbances::value(constant, 0.0), 0.5);
  EXPECT_EQ(Disturbances::value(step, 0.999), 0.0);
  EXPECT_EQ(Disturbances::value(step, 1.0), 2.0);
  EXPECT_EQ(Disturbances::value(pulse, 1.49), 3.0);
  EXPECT_EQ(Disturbances::value(pulse, 1.5), 0.0);
  EXPECT_EQ(Disturbances::value(sine, 1.0), 0.0);
  EXPECT_NEAR(Disturbances::value(sine, 2.5), 1.5 * std::sin(4.0 * 0.5 + 0.25), 1e-15);
}

TEST(Disturbances, ComponentsOnAChannelAdd) {
  Disturbances d;
  d.add({DisturbanceChannel::kX, DisturbanceKind::kConstant, 0.5});
  d.add({DisturbanceChannel::kX, DisturbanceKind::kStep, 1.0, 2.0});
  d.add({DisturbanceChannel::kZ, DisturbanceKind::kConstant, -0.25});
  const ForceVector w = d.evaluate(3.0);
  EXPECT_EQ(w[3], 1.5);
  EXPECT_EQ(w[5], -0.25);
  EXPECT_EQ(w[0], 0.0);
}

TEST(Disturbances, RejectsMoreComponentsThanItsCapacity) {
  Disturbances d;
  for (int i = 0; i < Disturbances::kCapacity; ++i) d.add({});
  EXPECT_THROW(d.add({}), std::invalid_argument);
}

}  // namespace
}  // namespace ladrc::plant

// The mixer of DESIGN.md section 2 and its inverse.

#include "plant/mixer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/mixer_inverse.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::plant {
namespace {

TEST(Mixer, InverseMixerUndoesTheMixer) {
  const QuadrotorParams p;
  const RotorVector s(3.1e5, 4.2e5, 3.9e5, 4.4e5);
  const CommandVector u = mix(p, s);
  const control::MixerGeometry<double> g{p.thrust_coeff, p.torque_coeff, p.arm_length, p.max_rotor_speed()};
  const std::array<double, 4> back = control::inverse_mix(g, {u[0], u[1], u[2], u[3]});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], s[i], 1e-9 * s[i]);
  // And the other way round: allocation then mixing returns the commands.
  const CommandVector u2 = mix(p, RotorVector(back[0], back[1], back[2], back[3]));
  EXPECT_LT((u2 - u).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace ladrc::plant

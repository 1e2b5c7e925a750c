// The mixer of DESIGN.md section 2 both ways: mix is the matrix P_A written out from the
// design, inverse_mix undoes it, and the clamp keeps every rotor inside what the motors give.

#include "control/mixer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace ladrc::control {
namespace {

// Paper Table 1: b = C_T, d = C_M, l; w_max = 1000 rad/s (hover needs ~627).
const MixerGeometry<double> kGeometry{1.0792e-5, 1.8992e-7, 0.225, 1000.0};

// The forward mixer U = P_A s written out from DESIGN.md section 2, independently of
// control/mixer.hpp:
//   U1 = b (s1 + s2 + s3 + s4)      U2 = b l (s1 - s2 - s3 + s4)
//   U3 = b l (-s1 - s2 + s3 + s4)   U4 = d (-s1 + s2 - s3 + s4)
Eigen::Matrix4d forward_matrix(const MixerGeometry<double>& g) {
  const double b = g.thrust_coeff, bl = b * g.arm_length, d = g.torque_coeff;
  Eigen::Matrix4d m;
  m << b, b, b, b, bl, -bl, -bl, bl, -bl, -bl, bl, bl, -d, d, -d, d;
  return m;
}

TEST(Mixer, MixIsTheForwardMatrix) {
  const Eigen::Matrix4d p = forward_matrix(kGeometry);
  const Eigen::Vector4d s(3.1e5, 4.2e5, 3.9e5, 4.4e5);
  const Eigen::Vector4d expected = p * s;
  const std::array<double, 4> u = mix(kGeometry, std::array<double, 4>{s[0], s[1], s[2], s[3]});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(u[i], expected[i], 1e-12 * expected.cwiseAbs().maxCoeff()) << "U" << i + 1;
}

TEST(Mixer, InverseMixRecoversRotorSquaresOfForwardMixer) {
  const Eigen::Matrix4d p = forward_matrix(kGeometry);
  const std::array<std::array<double, 4>, 4> cases = {{{4.0e5, 4.0e5, 4.0e5, 4.0e5},
                                                       {1.0e5, 9.0e5, 3.0e5, 7.5e5},
                                                       {0.0, 1.0e6, 0.0, 1.0e6},
                                                       {6.1e5, 2.2e5, 8.8e5, 1.0e3}}};
  for (const auto& squares : cases) {
    const Eigen::Vector4d s(squares[0], squares[1], squares[2], squares[3]);
    const Eigen::Vector4d u = p * s;
    const std::array<double, 4> back = inverse_mix(kGeometry, {u[0], u[1], u[2], u[3]});
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(back[i], s[i], 1e-12 * s.cwiseAbs().maxCoeff()) << "rotor " << i + 1;
    }
  }
}

TEST(Mixer, MixingTheAllocationGivesTheCommandsBack) {
  const std::array<double, 4> u = {18.0, 0.3, -0.2, 0.05};
  const std::array<double, 4> back = mix(kGeometry, inverse_mix(kGeometry, u));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], u[i], 1e-12 * 18.0) << "U" << i + 1;
}

TEST(Mixer, InverseMixIsTheMatrixInverseOfForwardMixer) {
  // Column by column: inverse_mix applied to unit commands reproduces P_A^-1.
  const Eigen::Matrix4d p_inv = forward_matrix(kGeometry).inverse();
  for (int j = 0; j < 4; ++j) {
    std::array<double, 4> e{};
    e[j] = 1.0;
    const std::array<double, 4> col = inverse_mix(kGeometry, e);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(col[i], p_inv(i, j), 1e-12 * p_inv.cwiseAbs().maxCoeff());
    }
  }
}

TEST(Mixer, ClampLimitsSquaresToZeroAndWMaxSquared) {
  const double top = kGeometry.rotor_speed_max * kGeometry.rotor_speed_max;
  const std::array<double, 4> clamped = clamp_rotor_squares(kGeometry, {-5.0, 0.5 * top, 3.0 * top, top});
  EXPECT_EQ(clamped[0], 0.0);
  EXPECT_EQ(clamped[1], 0.5 * top);
  EXPECT_EQ(clamped[2], top);
  EXPECT_EQ(clamped[3], top);
  // A yaw command beyond what two rotors can give saturates rather than reversing a motor.
  const std::array<double, 4> big_yaw = clamp_rotor_squares(
      kGeometry,
      inverse_mix(kGeometry, {4 * kGeometry.thrust_coeff * 0.5 * top, 0.0, 0.0, 10.0 * kGeometry.torque_coeff * top}));
  for (const double s : big_yaw) {
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, top);
  }
}

TEST(Mixer, ZeroThrustCommandHoldsEveryRotorAtIdle) {
  MixerGeometry<double> idle = kGeometry;
  idle.rotor_speed_min = 300.0;
  const std::array<double, 4> zero = clamp_rotor_squares(idle, inverse_mix(idle, {0.0, 0.0, 0.0, 0.0}));
  for (const double s : zero) EXPECT_EQ(s, 300.0 * 300.0);
  // Idle is a lower clamp only: squares between the bounds pass, w_max still caps.
  const double top = idle.rotor_speed_max * idle.rotor_speed_max;
  const std::array<double, 4> clamped = clamp_rotor_squares(idle, {-5.0, 0.5 * top, 3.0 * top, 1000.0});
  EXPECT_EQ(clamped[0], 9.0e4);
  EXPECT_EQ(clamped[1], 0.5 * top);
  EXPECT_EQ(clamped[2], top);
  EXPECT_EQ(clamped[3], 9.0e4);
}

}  // namespace
}  // namespace ladrc::control

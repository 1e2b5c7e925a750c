#pragma once
// Forward mixer (paper (2.4)): per-rotor thrust squares s_i = alpha_i w_i^2 to the body
// commands U = P_A s. Rotor 1 front-right in the paper's oblique cross; the signs below are
// the design's and define the convention for everything else.

#include "plant/quadrotor_params.hpp"
#include "plant/state.hpp"

namespace ladrc::plant {

// U1 = b sum(s); U2 = b l (s1 - s2 - s3 + s4); U3 = b l (-s1 - s2 + s3 + s4);
// U4 = d (-s1 + s2 - s3 + s4).
inline CommandVector mix(const QuadrotorParams& p, const RotorVector& s) {
  const double b = p.thrust_coeff;
  const double bl = b * p.arm_length;
  const double d = p.torque_coeff;
  return CommandVector(b * (s[0] + s[1] + s[2] + s[3]), bl * (s[0] - s[1] - s[2] + s[3]),
                       bl * (-s[0] - s[1] + s[2] + s[3]), d * (-s[0] + s[1] - s[2] + s[3]));
}

}  // namespace ladrc::plant

#pragma once
// The plant's state vector in DESIGN.md section 2 order. World frame z up; angles are
// roll phi, pitch theta, yaw psi [rad]; positions [m]; rates per second.

#include <Eigen/Core>

namespace ladrc::plant {

using StateVector = Eigen::Matrix<double, 12, 1>;
using RotorVector = Eigen::Matrix<double, 4, 1>;    // per rotor, index 0 = rotor 1
using CommandVector = Eigen::Matrix<double, 4, 1>;  // U1 [N], U2, U3, U4 [N m]
using ForceVector = Eigen::Matrix<double, 6, 1>;    // W1..W6: accelerations [rad/s^2, m/s^2]

enum StateIndex : int { kPhi = 0, kDphi, kTheta, kDtheta, kPsi, kDpsi, kX, kDx, kY, kDy, kZ, kDz, kStateSize };

// Column names for traces; fixed by DESIGN.md section 4.
inline constexpr const char* kStateNames[kStateSize] = {"phi", "dphi", "theta", "dtheta", "psi", "dpsi",
                                                        "x",   "dx",   "y",     "dy",     "z",   "dz"};

}  // namespace ladrc::plant

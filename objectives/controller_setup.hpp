#pragma once
// Builds the flight controllers from a gain set and the controller's nominal model of the
// aircraft. The true plant of a scenario (mass +30 %, a weak rotor) never reaches here.

#include <array>
#include <stdexcept>

#include "control/airframe_config.hpp"
#include "control/ladrc_cascade.hpp"
#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "control/pid_cascade.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::objectives {

using LadrcGainSet = control::LadrcGainSet<double>;
using PidGainSet = control::PidGainSet<double>;

// Nominal b0 of DESIGN.md section 3 for each loop: 1 for x, y, z; g for vx, vy; 1/m for vz;
// 1/Jy, 1/Jx, 1/Jz for theta, phi, psi.
std::array<double, control::kLoopCount> nominal_b0(const plant::QuadrotorParams& nominal);

// Both cascades are configured from nominal.airframe() (control/airframe_config.hpp).
// Throws std::invalid_argument naming the loop when a gain is not a positive finite number.
control::LadrcCascade<double> make_ladrc_cascade(
    const plant::QuadrotorParams& nominal, const LadrcGainSet& gains,
    control::EsoDiscretisation discretisation = control::EsoDiscretisation::kZeroOrderHold);

// The paper's PID baseline with the same structure and limits. Throws std::invalid_argument
// when a gain is negative or not finite.
control::PidCascade<double> make_pid_cascade(const plant::QuadrotorParams& nominal, const PidGainSet& gains);

}  // namespace ladrc::objectives

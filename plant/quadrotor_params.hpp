#pragma once
// Physical parameters of the quadrotor (paper Table 1) and the variations a scenario may
// apply to the true plant without telling the controller.

#include <string>
#include <vector>

#include "control/airframe.hpp"

namespace ladrc::plant {

// Periods of measurement the closed loop keeps to delay them (a fixed ring, no allocation).
inline constexpr int kMaxMeasurementDelay = 16;
// Longest control period accepted [s].
inline constexpr double kMaxSampleTime = 1.0;

struct QuadrotorParams {
  double mass = 1.731;              // m [kg]
  double gravity = 9.7913;          // g [m/s^2], Table 1's local value
  double arm_length = 0.225;        // l [m], rotor to centre
  double thrust_coeff = 1.0792e-5;  // C_T = b [N s^2/rad^2]
  double torque_coeff = 1.8992e-7;  // C_M = d [N m s^2/rad^2]
  double inertia_x = 9.5065e-3;     // Jx [kg m^2]
  double inertia_y = 1.0000e-2;     // Jy [kg m^2]
  double inertia_z = 1.6580e-2;     // Jz [kg m^2]
  double rotor_inertia = 6.0e-5;    // Jrz [kg m^2]
  double sample_time = 0.01;        // Ts [s], the control period
  // The paper gives no rotor limit. Default: twice the hover thrust per rotor, i.e.
  // w_max = sqrt(2) * w_hover = 886.1 rad/s, a common thrust-to-weight ratio of 2.
  // Zero or negative means "use that default" (see max_rotor_speed()).
  double rotor_speed_max = 0.0;  // w_max [rad/s]
  int substeps = 1;              // RK4 steps per control period
  // What a real aircraft adds to the paper's model (docs/model.md, "Motors and delay"). Each
  // is off at its default, which flies the paper's model exactly.
  double motor_time_constant = 0.0;  // tau_m [s]: first-order rotor dynamics; 0 = rotors follow at once
  double rotor_accel_max = 0.0;      // |dw/dt| limit [rad/s^2] of a lagging rotor; 0 = none
  int measurement_delay = 0;         // d: the controller acts on y[k - d] (whole control periods)
  double rotor_speed_min = 0.0;      // w_min [rad/s], idle: the lower clamp of every rotor

  // Rotor speed [rad/s] at which four healthy rotors carry the weight.
  double hover_rotor_speed() const;
  double max_rotor_speed() const;
  // The controller's nominal model of this aircraft (w_max resolved), from which every
  // controller configuration is built (control/airframe_config.hpp).
  control::Airframe<double> airframe() const;

  // Every violated rule, one message each, naming the field, its value and the rule.
  std::vector<std::string> validate() const;
};

// Changes to the true plant that the controller's nominal model never sees (paper 4.1,
// "analysis of robustness": mass +30 %, inertia -30 %).
struct PlantVariation {
  double mass_scale = 1.0;     // true mass = scale * nominal
  double inertia_scale = 1.0;  // true Jx, Jy, Jz = scale * nominal (rotor inertia unchanged)

  std::vector<std::string> validate() const;
};

}  // namespace ladrc::plant

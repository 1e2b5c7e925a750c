#include "plant/quadrotor_plant.hpp"

#include <algorithm>

namespace ladrc::plant {

QuadrotorPlant::QuadrotorPlant(const QuadrotorParams& nominal, const PlantVariation& variation)
    : true_params_(nominal) {
  true_params_.mass *= variation.mass_scale;
  true_params_.inertia_x *= variation.inertia_scale;
  true_params_.inertia_y *= variation.inertia_scale;
  true_params_.inertia_z *= variation.inertia_scale;
  // The rotor limit is a property of the motors: keep the nominal hover-based default
  // rather than letting a heavier true plant raise it.
  true_params_.rotor_speed_max = nominal.max_rotor_speed();
  const QuadrotorParams& p = true_params_;
  mixer_ = {p.thrust_coeff, p.torque_coeff, p.arm_length, p.rotor_speed_max, p.rotor_speed_min};
  a1_ = (p.inertia_y - p.inertia_z) / p.inertia_x;
  a3_ = (p.inertia_z - p.inertia_x) / p.inertia_y;
  a5_ = (p.inertia_x - p.inertia_y) / p.inertia_z;
  a2_ = p.rotor_inertia / p.inertia_x;
  a4_ = p.rotor_inertia / p.inertia_y;
  b1_ = 1.0 / p.inertia_x;
  b2_ = 1.0 / p.inertia_y;
  b3_ = 1.0 / p.inertia_z;
  inverse_mass_ = 1.0 / p.mass;
  // Rotors start where they carry the true weight (or as near as idle and w_max allow), so a
  // flight from rest starts in equilibrium with lag as it does without.
  initial_rotor_speed_ = std::min(std::max(p.hover_rotor_speed(), p.rotor_speed_min), p.rotor_speed_max);
}

}  // namespace ladrc::plant

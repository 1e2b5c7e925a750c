#pragma once
// The 12-state rigid-body model of DESIGN.md section 2 (paper (2.2) with the z-up
// correction), integrated by classic RK4 with rotor speeds held over each control period.
//
//   ddphi   = a1 dtheta dpsi + a2 Omega_r dtheta + b1 U2 + W1
//   ddtheta = a3 dphi dpsi   - a4 Omega_r dphi   + b2 U3 + W2
//   ddpsi   = a5 dphi dtheta                     + b3 U4 + W3
//   ddx = (cos phi sin theta cos psi + sin phi sin psi) U1/m + W4
//   ddy = (cos phi sin theta sin psi - sin phi cos psi) U1/m + W5
//   ddz =  cos phi cos theta U1/m - g + W6
//
// with a1 = (Jy-Jz)/Jx, a3 = (Jz-Jx)/Jy, a5 = (Jx-Jy)/Jz, a2 = Jrz/Jx, a4 = Jrz/Jy,
// b_i = 1/J, Omega_r = w1 - w2 + w3 - w4 and U = P_A diag(alpha) w^2 (2.4), (3.6).

#include "plant/disturbance.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/state.hpp"

namespace ladrc::plant {

// What stays constant over one control period under the zero-order hold.
struct HeldInputs {
  CommandVector commands = CommandVector::Zero();  // U1 [N], U2..U4 [N m], after faults
  double residual_rotor_speed = 0.0;               // Omega_r [rad/s]
};

class QuadrotorPlant {
 public:
  explicit QuadrotorPlant(const QuadrotorParams& nominal, const PlantVariation& variation = {});

  // Rotor speeds w [rad/s] and effectiveness alpha to the held commands (2.4), (3.6).
  HeldInputs hold(const RotorVector& rotor_speeds, const RotorVector& effectiveness) const;

  StateVector derivative(const StateVector& x, const HeldInputs& u, const ForceVector& w) const;

  // Advances x from t over one control period Ts (params.substeps RK4 steps). W is
  // evaluated at each RK4 stage time; an empty disturbance list costs nothing.
  void step(StateVector& x, double t, const HeldInputs& u, const Disturbances& disturbances) const;

  // Advances x from t by dt in `steps` RK4 steps; step() is this with dt = Ts.
  void integrate(StateVector& x, double t, double dt, int steps, const HeldInputs& u,
                 const Disturbances& disturbances) const;

  const QuadrotorParams& params() const { return true_params_; }

 private:
  QuadrotorParams true_params_;  // nominal parameters with the variation applied
  double a1_, a2_, a3_, a4_, a5_, b1_, b2_, b3_, inverse_mass_;
};

}  // namespace ladrc::plant

#include "plant/quadrotor_plant.hpp"

#include <cmath>

#include "plant/mixer.hpp"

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
  a1_ = (p.inertia_y - p.inertia_z) / p.inertia_x;
  a3_ = (p.inertia_z - p.inertia_x) / p.inertia_y;
  a5_ = (p.inertia_x - p.inertia_y) / p.inertia_z;
  a2_ = p.rotor_inertia / p.inertia_x;
  a4_ = p.rotor_inertia / p.inertia_y;
  b1_ = 1.0 / p.inertia_x;
  b2_ = 1.0 / p.inertia_y;
  b3_ = 1.0 / p.inertia_z;
  inverse_mass_ = 1.0 / p.mass;
}

HeldInputs QuadrotorPlant::hold(const RotorVector& rotor_speeds, const RotorVector& effectiveness) const {
  HeldInputs held;
  held.commands = mix(true_params_, effectiveness.cwiseProduct(rotor_speeds.cwiseProduct(rotor_speeds)));
  held.residual_rotor_speed = rotor_speeds[0] - rotor_speeds[1] + rotor_speeds[2] - rotor_speeds[3];
  return held;
}

StateVector QuadrotorPlant::derivative(const StateVector& x, const HeldInputs& u, const ForceVector& w) const {
  const control::SinCos phi = control::sin_cos(x[kPhi]), theta = control::sin_cos(x[kTheta]),
                        psi = control::sin_cos(x[kPsi]);
  const double sphi = phi.sin, cphi = phi.cos;
  const double stheta = theta.sin, ctheta = theta.cos;
  const double spsi = psi.sin, cpsi = psi.cos;
  const double omega_r = u.residual_rotor_speed;
  const double thrust_accel = u.commands[0] * inverse_mass_;  // U1/m [m/s^2]
  StateVector dx;
  dx[kPhi] = x[kDphi];
  dx[kDphi] = a1_ * x[kDtheta] * x[kDpsi] + a2_ * omega_r * x[kDtheta] + b1_ * u.commands[1] + w[0];
  dx[kTheta] = x[kDtheta];
  dx[kDtheta] = a3_ * x[kDphi] * x[kDpsi] - a4_ * omega_r * x[kDphi] + b2_ * u.commands[2] + w[1];
  dx[kPsi] = x[kDpsi];
  dx[kDpsi] = a5_ * x[kDphi] * x[kDtheta] + b3_ * u.commands[3] + w[2];
  dx[kX] = x[kDx];
  dx[kDx] = (cphi * stheta * cpsi + sphi * spsi) * thrust_accel + w[3];
  dx[kY] = x[kDy];
  dx[kDy] = (cphi * stheta * spsi - sphi * cpsi) * thrust_accel + w[4];
  dx[kZ] = x[kDz];
  dx[kDz] = cphi * ctheta * thrust_accel - true_params_.gravity + w[5];
  return dx;
}

void QuadrotorPlant::integrate(StateVector& x, double t, double dt, int steps, const HeldInputs& u,
                               const Disturbances& disturbances) const {
  const double h = dt / steps;
  const bool disturbed = !disturbances.empty();
  const ForceVector none = ForceVector::Zero();
  for (int i = 0; i < steps; ++i) {
    const double t0 = t + i * h;
    const ForceVector w0 = disturbed ? disturbances.evaluate(t0) : none;
    const ForceVector w_mid = disturbed ? disturbances.evaluate(t0 + 0.5 * h) : none;
    const ForceVector w1 = disturbed ? disturbances.evaluate(t0 + h) : none;
    const StateVector k1 = derivative(x, u, w0);
    const StateVector k2 = derivative(x + (0.5 * h) * k1, u, w_mid);
    const StateVector k3 = derivative(x + (0.5 * h) * k2, u, w_mid);
    const StateVector k4 = derivative(x + h * k3, u, w1);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
}

void QuadrotorPlant::step(StateVector& x, double t, const HeldInputs& u, const Disturbances& disturbances) const {
  integrate(x, t, true_params_.sample_time, true_params_.substeps, u, disturbances);
}

}  // namespace ladrc::plant

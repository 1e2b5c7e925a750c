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
//
// sin and cos are control/sin_cos.hpp's (within 1.5 units in the last place of the exact
// values), not the C library's: it inlines and vectorises, and the lane form below
// (step_lanes: N rollouts in structure-of-arrays form) runs the very same operations, so a
// lane's state equals the scalar step's bit for bit.

#include "control/sin_cos.hpp"
#include "plant/disturbance.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/state.hpp"

namespace ladrc::plant {

// What stays constant over one control period under the zero-order hold.
struct HeldInputs {
  CommandVector commands = CommandVector::Zero();  // U1 [N], U2..U4 [N m], after faults
  double residual_rotor_speed = 0.0;               // Omega_r [rad/s]
};

// N plant states side by side: v[i][l] is state i of lane l (DESIGN.md section 2 order).
template <int N>
struct alignas(64) StateLanes {
  double v[kStateSize][N];
};

// HeldInputs of N lanes: commands[j][l] is U_{j+1} of lane l, residual[l] its Omega_r.
template <int N>
struct alignas(64) HeldLanes {
  double commands[4][N];
  double residual[N];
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

  // step() for N lanes at once, each with its own state and held inputs, the same time and
  // disturbances: lane l ends exactly where step() would take it.
  template <int N>
  void step_lanes(StateLanes<N>& x, double t, const HeldLanes<N>& u, const Disturbances& disturbances) const;

  // hold() for N lanes: w[i][l] and the effectiveness alpha[i], the same for every lane.
  template <int N>
  void hold_lanes(const double (&__restrict w)[4][N], const RotorVector& effectiveness,
                  HeldLanes<N>& __restrict held) const;

  const QuadrotorParams& params() const { return true_params_; }

 private:
  // The lane arguments never overlap (__restrict): without that promise the compiler would
  // need more run-time overlap checks than it allows and leave the loops scalar.
  template <int N>
  void derivative_lanes(const StateLanes<N>& __restrict x, const HeldLanes<N>& __restrict u, const ForceVector& w,
                        StateLanes<N>& __restrict dx) const;

  QuadrotorParams true_params_;  // nominal parameters with the variation applied
  double a1_, a2_, a3_, a4_, a5_, b1_, b2_, b3_, inverse_mass_;
};

// The lane forms spell out the operations of hold(), derivative() and integrate() in the
// same order (Eigen evaluates those coefficient by coefficient, left to right), so that
// rounding is the same; tests/batched_rollout_test.cpp checks the equality.

template <int N>
void QuadrotorPlant::hold_lanes(const double (&__restrict w)[4][N], const RotorVector& effectiveness,
                                HeldLanes<N>& __restrict held) const {
  const double b = true_params_.thrust_coeff;
  const double bl = b * true_params_.arm_length;
  const double d = true_params_.torque_coeff;
  const double a0 = effectiveness[0], a1 = effectiveness[1], a2 = effectiveness[2], a3 = effectiveness[3];
  for (int l = 0; l < N; ++l) {
    const double s0 = a0 * (w[0][l] * w[0][l]), s1 = a1 * (w[1][l] * w[1][l]);
    const double s2 = a2 * (w[2][l] * w[2][l]), s3 = a3 * (w[3][l] * w[3][l]);
    held.commands[0][l] = b * (s0 + s1 + s2 + s3);
    held.commands[1][l] = bl * (s0 - s1 - s2 + s3);
    held.commands[2][l] = bl * (-s0 - s1 + s2 + s3);
    held.commands[3][l] = d * (-s0 + s1 - s2 + s3);
    held.residual[l] = w[0][l] - w[1][l] + w[2][l] - w[3][l];
  }
}

template <int N>
void QuadrotorPlant::derivative_lanes(const StateLanes<N>& __restrict xs, const HeldLanes<N>& __restrict u,
                                      const ForceVector& w, StateLanes<N>& __restrict dxs) const {
  alignas(64) double sphi[N], cphi[N], stheta[N], ctheta[N], spsi[N], cpsi[N];
  control::sin_cos_lanes<N>(xs.v[kPhi], sphi, cphi);
  control::sin_cos_lanes<N>(xs.v[kTheta], stheta, ctheta);
  control::sin_cos_lanes<N>(xs.v[kPsi], spsi, cpsi);
  const auto& x = xs.v;
  auto& dx = dxs.v;
  const double w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3], w4 = w[4], w5 = w[5];
  const double g = true_params_.gravity;
  for (int l = 0; l < N; ++l) {
    const double omega_r = u.residual[l];
    const double thrust_accel = u.commands[0][l] * inverse_mass_;
    dx[kPhi][l] = x[kDphi][l];
    dx[kDphi][l] = a1_ * x[kDtheta][l] * x[kDpsi][l] + a2_ * omega_r * x[kDtheta][l] + b1_ * u.commands[1][l] + w0;
    dx[kTheta][l] = x[kDtheta][l];
    dx[kDtheta][l] = a3_ * x[kDphi][l] * x[kDpsi][l] - a4_ * omega_r * x[kDphi][l] + b2_ * u.commands[2][l] + w1;
    dx[kPsi][l] = x[kDpsi][l];
    dx[kDpsi][l] = a5_ * x[kDphi][l] * x[kDtheta][l] + b3_ * u.commands[3][l] + w2;
    dx[kX][l] = x[kDx][l];
    dx[kDx][l] = (cphi[l] * stheta[l] * cpsi[l] + sphi[l] * spsi[l]) * thrust_accel + w3;
    dx[kY][l] = x[kDy][l];
    dx[kDy][l] = (cphi[l] * stheta[l] * spsi[l] - sphi[l] * cpsi[l]) * thrust_accel + w4;
    dx[kZ][l] = x[kDz][l];
    dx[kDz][l] = cphi[l] * ctheta[l] * thrust_accel - g + w5;
  }
}

template <int N>
void QuadrotorPlant::step_lanes(StateLanes<N>& x, double t, const HeldLanes<N>& u,
                                const Disturbances& disturbances) const {
  const int steps = true_params_.substeps;
  const double h = true_params_.sample_time / steps;
  const bool disturbed = !disturbances.empty();
  const ForceVector none = ForceVector::Zero();
  StateLanes<N> k1, k2, k3, k4, stage;
  auto advance = [](const StateLanes<N>& __restrict from, double step, const StateLanes<N>& __restrict slope,
                    StateLanes<N>& __restrict to) {
    for (int i = 0; i < kStateSize; ++i) {
      for (int l = 0; l < N; ++l) to.v[i][l] = from.v[i][l] + step * slope.v[i][l];
    }
  };
  for (int i = 0; i < steps; ++i) {
    const double t0 = t + i * h;
    const ForceVector w0 = disturbed ? disturbances.evaluate(t0) : none;
    const ForceVector w_mid = disturbed ? disturbances.evaluate(t0 + 0.5 * h) : none;
    const ForceVector w1 = disturbed ? disturbances.evaluate(t0 + h) : none;
    derivative_lanes(x, u, w0, k1);
    advance(x, 0.5 * h, k1, stage);
    derivative_lanes(stage, u, w_mid, k2);
    advance(x, 0.5 * h, k2, stage);
    derivative_lanes(stage, u, w_mid, k3);
    advance(x, h, k3, stage);
    derivative_lanes(stage, u, w1, k4);
    const double sixth = h / 6.0;
    for (int s = 0; s < kStateSize; ++s) {
      for (int l = 0; l < N; ++l) {
        x.v[s][l] += sixth * (k1.v[s][l] + 2.0 * k2.v[s][l] + 2.0 * k3.v[s][l] + k4.v[s][l]);
      }
    }
  }
}

}  // namespace ladrc::plant

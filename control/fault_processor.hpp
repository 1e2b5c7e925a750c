#pragma once
// Fault processor: time-delay control (TDC) between the cascade's commands U and the inverse
// mixer (paper 3.3, (3.6)-(3.14) and Remark 3.1, in the corrected form of DESIGN.md section 3).
// It cancels an actuator deficit (a rotor delivering only alpha_i of its thrust, (3.6))
// without detecting the fault: it reads last period's deficit off the measured accelerations
// and adds it to this period's command.
//
// Per axis j (U1 thrust [N]; U2 roll, U3 pitch, U4 yaw torque [N m]) the nominal decoupled
// model (2.5) and the altitude model of Remark 3.1 (z up, DESIGN.md section 2) read
//   ddphi   = a1 dtheta dpsi + U2/Jx        ddtheta = a3 dphi dpsi + U3/Jy
//   ddpsi   = a5 dphi dtheta + U4/Jz        ddz     = cos phi cos theta U1/m - g
// With the command actually delivered U' = P_A P w^2 ((3.6)-(3.7)) in place of U_A, the
// deficit g = U' - U_A ((3.9), here in command units, i.e. B^+ applied) is estimated from
// period k-1 ((3.12)-(3.14)):
//   acc(k)  = (y(k) - y(k-1)) / Ts           backward difference of the measured rates dphi,
//                                            dtheta, dpsi and the vertical velocity dz:
//                                            the mean acceleration over [t_{k-1}, t_k), when
//                                            the rotor speeds of U_A(k-1) were held
//   graw_2  = Jx (acc_phi(k)   - a1 dtheta_m dpsi_m)   - Ubar_2(k-1)     (and U3, U4 alike)
//   graw_1  = m (acc_z(k) + g) / (cos phi_m cos theta_m) - Ubar_1(k-1)
//   g_f(k)  = g_f(k-1) + lambda (graw(k) - g_f(k-1)),  lambda = 1 - exp(-Ts / filter_tau)
//   U_A(k)  = clamp(U(k) - clamp(g_f(k), +-max_correction), actuator limits)      ((3.11))
// where _m is the mean of the measurements at k-1 and k (the model's f at mid-period, a
// second-order accurate stand-in for its mean over the period) and Ubar(k-1) is U_A(k-1) as
// the healthy rotors realise it: P_A clamp(P_A^-1 U_A(k-1), 0, w_max^2) with the nominal
// geometry.
//
// Why Ubar and not U_A itself: a rotor held at its clamp delivers less than U_A asked, which
// by the formula above is indistinguishable from a fault. Compared with U_A, the estimate
// would grow the correction, the command would ask still more of the clamped rotor, and the
// estimate would wind up until the saturation ended (then unwind with filter_tau, an
// overshoot). Compared with what the rotors can realise, a clamp is not a deficit, so the
// estimate holds the true deficit (fault and model mismatch) whatever the saturation: the
// processor's analogue of feeding the ESO the clamped input. The clamps on U_A (the cascade's
// actuator limits) and on |g_f| (max_correction) remain as a bound on what noise or an
// implausible measurement can do.
//
// What f includes: the coupling terms a1 dtheta dpsi, a3 dphi dpsi, a5 dphi dtheta of (2.5),
// from the measured rates. It omits the gyroscopic a2 Omega_r dtheta, -a4 Omega_r dphi: they
// need the rotor speeds, and Remark 3.1's decoupled model may drop them. Whatever f leaves out
// the processor treats as deficit and cancels; for the gyroscopic term that is at most
// Jx a2 |Omega_r dtheta| = Jrz |Omega_r dtheta| ~ 6e-5 * 300 * 1 = 0.02 N m at full rotor
// asymmetry and 1 rad/s, half a percent of the 3.8 N m torque limit (docs/fault_tolerance.md).
//
// With no fault, a plant equal to the nominal model and no noise, graw is the model's
// discretisation residual (exactly 0 in a settled hover), so U_A = U. With noise, the
// filtered differentiator turns measurement noise of sigma on a rate into a correction of
// about J sigma / filter_tau (docs/fault_tolerance.md). Note that TDC cancels every mismatch
// between the plant and the nominal model, not only faults: with a heavier airframe it
// supplies the missing thrust, which is its purpose (the cascade then sees its nominal plant).
//
// In a settled state with the correction fixed at g, the loop converges as
// g_f(k) = (1 - lambda alpha) g_f(k-1) + ..., i.e. with time constant ~ filter_tau / alpha for
// a rotor at effectiveness alpha (stable for lambda alpha < 2, always true here).
//
// Non-finite measurements or commands are refused: the command is passed through with the
// last correction, the state is not updated, and the next period re-primes (stores the
// measurement without estimating, since its difference would span two periods).
//
// Header-only, standard library only, no allocation, no exceptions, no virtual calls.

#include <array>
#include <cmath>

#include "attributes.hpp"
#include "cascade_limits.hpp"
#include "measurement.hpp"
#include "mixer.hpp"
#include "scalar_ops.hpp"
#include "sin_cos.hpp"

namespace ladrc::control {

template <class T>
struct FaultProcessorConfig {
  T sample_time{};  // Ts [s]
  // The nominal model (never the true plant): m [kg], g [m/s^2], Jx, Jy, Jz [kg m^2].
  T mass{};
  T gravity{};
  T inertia_x{}, inertia_y{}, inertia_z{};
  // Nominal allocation geometry: what the healthy rotors realise of a command (see Ubar).
  MixerGeometry<T> mixer{};
  // Actuator limits that bound U_A: U1 in [0, thrust_max], |U2|, |U3|, |U4| <= torque max.
  CascadeLimits<T> limits{};
  // Low-pass time constant on the deficit estimate [s]; 0 = unfiltered (the paper's
  // one-step TDC). Default 0.1 s from the trade-off measured in docs/fault_tolerance.md: on
  // paper_rotor_fault it halves the fault's peak position deviation (noise-free) while 5 %
  // noise on dz (sigma 0.05 m/s) becomes a thrust correction of sd m sigma / tau = 0.87 N,
  // 5 % of the hover thrust; 0.05 s doubles that, unfiltered it saturates the rotors.
  T filter_tau = T(0.1);
  // |g_f| per axis is bounded by this fraction of that axis's actuator limit. A total loss of
  // one rotor at full speed is a deficit of 1/4 of the thrust range and 1/2 of the roll or
  // pitch torque range, so 0.5 never clips a single-rotor deficit the rotors could still cover.
  T max_correction_fraction = T(0.5);
  // Below this cos(phi) cos(theta) the thrust estimate holds (1/cos amplifies noise and the
  // altitude model of Remark 3.1 is a small-angle model): 0.5 is 60 deg of combined tilt.
  T min_tilt_cosine = T(0.5);
};

// Everything the processor remembers between periods; plain and copyable. MaskOf<T> is bool
// for float and double (control/scalar_ops.hpp).
template <class T>
struct FaultProcessorState {
  Measurement<T> y_prev{};           // y(k-1), the last accepted measurement
  std::array<T, 4> realised_prev{};  // Ubar(k-1): U_A(k-1) as the healthy rotors realise it
  std::array<T, 4> deficit{};        // g_f: filtered deficit estimate [N, N m, N m, N m]
  std::array<T, 4> deficit_raw{};    // graw of the last period (for traces and tests)
  MaskOf<T> primed{};                // y_prev and realised_prev describe the last period
};

// The constants a period uses, fixed when the processor is configured: the nominal model
// of the config, 1/Ts, the filter gain lambda, the coupling coefficients a1, a3, a5 of (2.5),
// and the bounds on U_A and on |g_f| per axis.
template <class T>
struct FaultProcessorLaw {
  T inverse_sample_time{}, filter_gain{};
  T mass{}, gravity{}, inertia_x{}, inertia_y{}, inertia_z{};
  T a1{}, a3{}, a5{};
  T min_tilt_cosine{};
  MixerGeometry<T> mixer{};
  std::array<T, 4> lower{}, upper{}, max_correction{};
};

// The law of a valid config (what FaultProcessor::configure keeps; a simulator rebuilds it
// from a FaultProcessor's public config).
template <class T>
FaultProcessorLaw<T> fault_processor_law(const FaultProcessorConfig<T>& c) {
  FaultProcessorLaw<T> law;
  law.inverse_sample_time = T(1) / c.sample_time;
  law.filter_gain = c.filter_tau > T(0) ? T(1) - std::exp(-c.sample_time / c.filter_tau) : T(1);
  law.mass = c.mass;
  law.gravity = c.gravity;
  law.inertia_x = c.inertia_x;
  law.inertia_y = c.inertia_y;
  law.inertia_z = c.inertia_z;
  law.a1 = (c.inertia_y - c.inertia_z) / c.inertia_x;
  law.a3 = (c.inertia_z - c.inertia_x) / c.inertia_y;
  law.a5 = (c.inertia_x - c.inertia_y) / c.inertia_z;
  law.min_tilt_cosine = c.min_tilt_cosine;
  law.mixer = c.mixer;
  law.upper = {c.limits.thrust_max, c.limits.roll_torque_max, c.limits.pitch_torque_max, c.limits.yaw_torque_max};
  law.lower = {T(0), -law.upper[1], -law.upper[2], -law.upper[3]};
  for (int j = 0; j < 4; ++j) law.max_correction[j] = c.max_correction_fraction * law.upper[j];
  return law;
}

// Ubar = P_A clamp(P_A^-1 U_A, 0, w_max^2) (2.4): what healthy rotors deliver of U_A.
template <class T, class V>
std::array<V, 4> realised_command(const FaultProcessorLaw<T>& law, const std::array<V, 4>& u_a) {
  return mix(law.mixer, clamp_rotor_squares(law.mixer, inverse_mix(law.mixer, u_a)));
}

// One period of the processor, the law itself: measurement y(k) and cascade command U(k) ->
// U_A(k) for the mixer. Over a value type V with the law's constants in T (V = T for the
// runtime; a simulator's lanes with T = double): no branch on a value, so a refused period
// (non-finite inputs) and the tilt hold are selects (control/scalar_ops.hpp).
template <class T, class V>
std::array<V, 4> fault_processor_update(const FaultProcessorLaw<T>& law, FaultProcessorState<V>& s,
                                        const Measurement<V>& y, const std::array<V, 4>& u) noexcept {
  using Mask = MaskOf<V>;
  const Mask accepted = all_finite(u[0], u[1], u[2], u[3], y.phi, y.dphi, y.theta, y.dtheta, y.dpsi, y.dz);
  // The estimate, from the measurement of the last accepted period (kept where not primed).
  const Mask estimating = accepted & s.primed;
  const Measurement<V>& p = s.y_prev;
  const T half = T(0.5);
  const V dphi_m = half * (y.dphi + p.dphi);
  const V dtheta_m = half * (y.dtheta + p.dtheta);
  const V dpsi_m = half * (y.dpsi + p.dpsi);
  // cos from control/sin_cos.hpp (the C library's for float).
  const V tilt_cos = sin_cos_of(half * (y.phi + p.phi)).cos * sin_cos_of(half * (y.theta + p.theta)).cos;
  // The thrust axis holds when the tilt is beyond the model: raw[0] keeps its last value and
  // is not re-filtered, so the estimate stays where it was. (tilt_low is not !tilt_ok: both
  // are false for NaN.)
  const Mask tilt_ok = tilt_cos >= law.min_tilt_cosine;
  const Mask tilt_low = tilt_cos < law.min_tilt_cosine;
  const std::array<V, 4>& ubar = s.realised_prev;
  const T inv_ts = law.inverse_sample_time;
  std::array<V, 4> raw;
  raw[0] = select(tilt_ok, law.mass * ((y.dz - p.dz) * inv_ts + law.gravity) / tilt_cos - ubar[0], s.deficit_raw[0]);
  raw[1] = law.inertia_x * ((y.dphi - p.dphi) * inv_ts - law.a1 * dtheta_m * dpsi_m) - ubar[1];
  raw[2] = law.inertia_y * ((y.dtheta - p.dtheta) * inv_ts - law.a3 * dphi_m * dpsi_m) - ubar[2];
  raw[3] = law.inertia_z * ((y.dpsi - p.dpsi) * inv_ts - law.a5 * dphi_m * dtheta_m) - ubar[3];
  for (int j = 0; j < 4; ++j) {
    V next =
        clamp(s.deficit[j] + law.filter_gain * (raw[j] - s.deficit[j]), -law.max_correction[j], law.max_correction[j]);
    if (j == 0) next = select(tilt_low, s.deficit[0], next);
    s.deficit_raw[j] = select(estimating, raw[j], s.deficit_raw[j]);
    s.deficit[j] = select(estimating, next, s.deficit[j]);
  }
  for (V Measurement<V>::*signal : kMeasurementSignals<V>) {
    s.y_prev.*signal = select(accepted, y.*signal, s.y_prev.*signal);
  }
  // A refused period re-primes: its difference would span two periods.
  s.primed = accepted;
  // U_A = clamp(U - g_f, actuator limits), (3.11) in command units.
  std::array<V, 4> u_a;
  for (int j = 0; j < 4; ++j) u_a[j] = clamp(u[j] - s.deficit[j], law.lower[j], law.upper[j]);
  const std::array<V, 4> realised = realised_command(law, u_a);
  for (int j = 0; j < 4; ++j) s.realised_prev[j] = select(accepted, realised[j], s.realised_prev[j]);
  return u_a;
}

template <class T>
class FaultProcessor {
 public:
  using State = FaultProcessorState<T>;
  using Command = std::array<T, 4>;

  // Precomputes the filter and the model constants. False (previous configuration kept) when
  // Ts, m, g, an inertia, a mixer coefficient or w_max is not finite and > 0, filter_tau is
  // not finite and >= 0, a limit is invalid, max_correction_fraction is not in (0, 1] or
  // min_tilt_cosine is not in (0, 1].
  LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
  bool configure(const FaultProcessorConfig<T>& c) {
    for (const T v : {c.sample_time, c.mass, c.gravity, c.inertia_x, c.inertia_y, c.inertia_z, c.mixer.thrust_coeff,
                      c.mixer.torque_coeff, c.mixer.arm_length, c.mixer.rotor_speed_max}) {
      if (!(std::isfinite(v) && v > T(0))) return false;
    }
    if (!(std::isfinite(c.filter_tau) && c.filter_tau >= T(0))) return false;
    if (!c.limits.valid()) return false;
    if (!(c.max_correction_fraction > T(0) && c.max_correction_fraction <= T(1))) return false;
    if (!(c.min_tilt_cosine > T(0) && c.min_tilt_cosine <= T(1))) return false;
    config_ = c;
    law_ = fault_processor_law(c);
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  const FaultProcessorConfig<T>& config() const { return config_; }
  // Filter gain per period, 1 - exp(-Ts / filter_tau) (1 when unfiltered).
  T filter_gain() const { return law_.filter_gain; }

  // A state consistent with an equilibrium at measurement y0 under command u_eq (in hover:
  // (m g, 0, 0, 0)): no deficit, primed, so the first period already estimates.
  State initial_state(const Measurement<T>& y0, const Command& u_eq) const noexcept {
    State s;
    s.y_prev = y0;
    s.realised_prev = realised_command(law_, u_eq);
    s.primed = true;
    return s;
  }

  // One period: measurement y(k) and cascade command U(k) -> U_A(k) for the mixer
  // (fault_processor_update above). An unconfigured processor passes U through.
  Command step(State& s, const Measurement<T>& y, const Command& u) const noexcept {
    if (!configured_) return u;
    return fault_processor_update(law_, s, y, u);
  }

 private:
  FaultProcessorConfig<T> config_{};
  FaultProcessorLaw<T> law_{};
  bool configured_ = false;
};

}  // namespace ladrc::control

#pragma once
// Linear extended state observer (ESO, paper (3.1)-(3.4)) for a plant of order n = Order,
//   y^(n) = f + b0 u,
// with the total disturbance f appended as state n+1:
//   z = (y, y', ..., y^(n-1), f),  z' = A z + B u,  y = C z,
// A the shift matrix (ones on the superdiagonal), B = b0 e_{n-1} (0-based), C = e_0^T.
// All observer poles sit at -w0, i.e. the continuous gains are the binomial coefficients of
// (s + w0)^(n+1), paper (3.3)-(3.4): n = 1: (2 w0, w0^2); n = 2: (3 w0, 3 w0^2, w0^3).
//
// Two discretisations (EsoDiscretisation), both with the same per-step protocol:
//   step(state, y(k))   reads u(k-1) = state.u_prev, leaves in state.z the estimate zhat(k)
//                       from which u(k) is computed;
//   record_input(state, u(k))  stores the input actually applied over [k Ts, (k+1) Ts) (after
//                       clamping: what the observer must see, which is its anti-windup).
//
// kZeroOrderHold (default): exact ZOH discretisation in current-estimator form (Miklosovic,
// Radke, Gao, ACC 2006). With Phi = e^{A Ts} (entries Ts^j/j!) and Gamma = int_0^Ts e^{A t}
// dt B:
//   predict  zbar(k) = Phi zhat(k-1) + Gamma u(k-1)
//   correct  zhat(k) = zbar(k) + L (y(k) - C zbar(k))
// The estimation error obeys e(k) = (I - L C) Phi e(k-1) exactly on a ZOH-sampled plant with
// constant f, and L places all n+1 eigenvalues of (I - L C) Phi at beta = exp(-w0 Ts):
//   n = 1: L = (1 - beta^2, (1 - beta)^2 / Ts)
//   n = 2: L = (1 - beta^3, 3/(2 Ts) (1 - beta)^2 (1 + beta), (1 - beta)^3 / Ts^2)
// (tests/eso_test.cpp checks the characteristic polynomial against (lambda - beta)^(n+1)).
// Stable for every w0 Ts > 0; the current measurement y(k) enters the estimate used at k.
//
// kEuler: forward Euler of (3.2),
//   zhat(k) = zhat(k-1) + Ts (A zhat(k-1) + B u(k-1) + L_c (y(k-1) - zhat_1(k-1))),
// so the estimate used to compute u(k) was propagated from k-1 with y(k-1) and u(k-1); y(k)
// only enters at the next step (the state keeps it in y_prev). Error matrix I + Ts (A - L_c C),
// eigenvalues 1 - w0 Ts: the observer alone diverges for w0 Ts > 2, and joined to a sampled
// plant the loop loses stability far earlier (DESIGN.md section 3: w0 Ts ~ 0.86 at wc = 15).
//
// The period's law is eso_update, a template over the scalar that the simulator's lane form
// instantiates too (simulation/lanes.hpp): one text for the runtime and every rollout.
//
// Header-only, standard library only, no allocation, no exceptions: firmware compiles it.

#include <array>
#include <cmath>

#include "attributes.hpp"
#include "ladrc_gains.hpp"
#include "scalar_ops.hpp"

namespace ladrc::control {

// Everything an ESO remembers between periods; plain and copyable.
template <class T, int Order>
struct EsoState {
  std::array<T, Order + 1> z{};  // estimate: z[0] = y, ..., z[Order] = total disturbance f
  T u_prev{};                    // u(k-1): input applied over the last period, after clamping
  T y_prev{};                    // y(k-1): last accepted measurement (used by kEuler only)
};

// The discrete observer as one period needs it: b0, Ts and the correction gains (L for
// kZeroOrderHold, Ts L_c for kEuler), fixed when the gains are set.
template <class T, int Order>
struct EsoCoefficients {
  T b0{};
  T sample_time{};
  std::array<T, Order + 1> correction{};
  EsoDiscretisation discretisation = EsoDiscretisation::kZeroOrderHold;
};

// One period of the observer, the law itself: zhat(k) from y(k), s.z = zhat(k-1) and
// s.u_prev = u(k-1) (s.y_prev = y(k-1) for kEuler). Over any T with element-wise arithmetic
// (float, double, or a simulator's lanes): no branch on a value. The caller checks y for
// finiteness (Ladrc refuses non-finite input). Each estimate is its own named value, not an
// array filled element by element: the vectoriser would read such an array back as pairs,
// which stalls on the stores it just made.
template <class T, int Order>
LADRC_ALWAYS_INLINE std::array<T, Order + 1> eso_estimate(const EsoCoefficients<T, Order>& c,
                                                          const EsoState<T, Order>& s, const T& y) noexcept {
  const T& ts = c.sample_time;
  const T& b0 = c.b0;
  const std::array<T, Order + 1>& l = c.correction;
  const T& u = s.u_prev;
  const std::array<T, Order + 1>& z = s.z;
  if (c.discretisation == EsoDiscretisation::kZeroOrderHold) {
    // Phi z + Gamma u in nested form: at an equilibrium (z_{n+1} = -b0 u) the bracket is
    // exactly zero, so a hovering observer does not drift by rounding.
    if constexpr (Order == 1) {
      const T zbar0 = z[0] + ts * (z[1] + b0 * u);
      const T innovation = y - zbar0;
      return {zbar0 + l[0] * innovation, z[1] + l[1] * innovation};
    } else {
      const T accel = z[2] + b0 * u;
      const T zbar0 = z[0] + ts * (z[1] + T(0.5) * ts * accel);
      const T zbar1 = z[1] + ts * accel;
      const T innovation = y - zbar0;
      return {zbar0 + l[0] * innovation, zbar1 + l[1] * innovation, z[2] + l[2] * innovation};
    }
  } else {
    const T innovation = s.y_prev - z[0];
    if constexpr (Order == 1) {
      return {z[0] + ts * (z[1] + b0 * u) + l[0] * innovation, z[1] + l[1] * innovation};
    } else {
      return {z[0] + ts * z[1] + l[0] * innovation, z[1] + ts * (z[2] + b0 * u) + l[1] * innovation,
              z[2] + l[2] * innovation};
    }
  }
}

// The same period applied to s: s.z = zhat(k), s.y_prev = y(k).
template <class T, int Order>
void eso_update(const EsoCoefficients<T, Order>& c, EsoState<T, Order>& s, const T& y) noexcept {
  s.z = eso_estimate(c, s, y);
  s.y_prev = y;
}

template <class T, int Order>
class Eso {
  static_assert(Order == 1 || Order == 2, "the ESO is implemented for plant orders 1 and 2");

 public:
  static constexpr int kStates = Order + 1;
  using State = EsoState<T, Order>;
  using Coefficients = EsoCoefficients<T, Order>;
  using Vector = std::array<T, kStates>;
  using Matrix = std::array<std::array<T, kStates>, kStates>;

  // Precomputes the discrete observer. b0 > 0 [y^(n) per unit u], w0 > 0 [rad/s], Ts > 0 [s],
  // all finite; otherwise returns false and keeps the previous configuration.
  LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
  bool configure(T b0, T w0, T sample_time, EsoDiscretisation discretisation = EsoDiscretisation::kZeroOrderHold) {
    if (!positive_finite(b0) || !positive_finite(w0) || !positive_finite(sample_time)) {
      return false;
    }
    Vector l{};
    const T ts = sample_time;
    if (discretisation == EsoDiscretisation::kZeroOrderHold) {
      const T beta = std::exp(-w0 * ts);
      const T one_minus = T(1) - beta;
      if constexpr (Order == 1) {
        l = {T(1) - beta * beta, one_minus * one_minus / ts};
      } else {
        l = {T(1) - beta * beta * beta, T(1.5) / ts * one_minus * one_minus * (T(1) + beta),
             one_minus * one_minus * one_minus / (ts * ts)};
      }
    } else {
      // Ts L_c with L_c the binomial gains of (s + w0)^(n+1).
      if constexpr (Order == 1) {
        l = {ts * T(2) * w0, ts * w0 * w0};
      } else {
        l = {ts * T(3) * w0, ts * T(3) * w0 * w0, ts * w0 * w0 * w0};
      }
    }
    for (const T v : l) {
      if (!std::isfinite(v)) return false;
    }
    c_ = Coefficients{b0, ts, l, discretisation};
    w0_ = w0;
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  T b0() const { return c_.b0; }
  T w0() const { return w0_; }
  T sample_time() const { return c_.sample_time; }
  EsoDiscretisation discretisation() const { return c_.discretisation; }
  // Discrete correction gains: L for kZeroOrderHold, Ts L_c for kEuler.
  const Vector& correction_gains() const { return c_.correction; }
  // Everything step() applies (eso_update above).
  const Coefficients& coefficients() const { return c_; }

  // A state consistent with an equilibrium at output y0, rate dy0 (used for Order 2 only;
  // for Order 1 the rate is not a state) and constant input u_eq: the disturbance estimate is
  // the f that balances u_eq, f = -b0 u_eq (the vz loop in hover: -b0 m g = -g for nominal
  // b0 = 1/m, DESIGN.md section 3).
  State initial_state(T y0, T dy0, T u_eq) const noexcept {
    State s{};
    s.z[0] = y0;
    if constexpr (Order == 2)
      s.z[1] = dy0;
    else
      (void)dy0;
    s.z[Order] = -c_.b0 * u_eq;
    s.u_prev = u_eq;
    s.y_prev = y0;
    return s;
  }

  // One period: consumes y(k) and s.u_prev = u(k-1); afterwards s.z = zhat(k). The caller
  // checks y for finiteness (Ladrc refuses non-finite input before calling this).
  void step(State& s, T y) const noexcept { eso_update(c_, s, y); }

  // Same period with u(k-1) given explicitly (for observer-only use).
  void step(State& s, T y, T u_prev) const noexcept {
    s.u_prev = u_prev;
    step(s, y);
  }

  // Stores u(k), the input applied over the coming period.
  static void record_input(State& s, T u) { s.u_prev = u; }

  // The estimation-error map e(k) = M e(k-1) (e = true extended state - estimate):
  // (I - L C) Phi for kZeroOrderHold, I + Ts (A - L_c C) for kEuler (with respect to the
  // Euler model of the plant). Not for the hot path; for tests and analysis.
  Matrix error_dynamics() const {
    // Phi = e^{A Ts} (entries Ts^(j-i)/(j-i)!) for ZOH, its first-order truncation for Euler.
    const bool euler = c_.discretisation == EsoDiscretisation::kEuler;
    const Vector& l = c_.correction;
    Matrix phi{};
    for (int i = 0; i < kStates; ++i) {
      T term = T(1);
      for (int j = i; j < kStates && !(euler && j > i + 1); ++j) {
        phi[i][j] = term;
        term = term * c_.sample_time / T(j - i + 1);
      }
    }
    Matrix m{};
    for (int i = 0; i < kStates; ++i) {
      for (int j = 0; j < kStates; ++j) {
        if (!euler) {
          m[i][j] = phi[i][j] - l[i] * phi[0][j];
        } else {
          m[i][j] = phi[i][j] - (j == 0 ? l[i] : T(0));
        }
      }
    }
    return m;
  }

 private:
  static bool positive_finite(T v) { return std::isfinite(v) && v > T(0); }

  Coefficients c_{};
  T w0_{};
  bool configured_ = false;
};

}  // namespace ladrc::control

#pragma once
// Linear ADRC of order n = Order: the ESO of control/eso.hpp plus Gao's control law
// (DESIGN.md section 3; the paper's (3.5) is misprinted):
//   u0 = wc (r - z1)                       n = 1
//   u0 = wc^2 (r - z1) - 2 wc z2           n = 2   (kp = wc^2, kd = 2 wc, text after (3.5))
//   u  = clamp((u0 - z_{n+1}) / b0, u_min, u_max)
// With a correct disturbance estimate the plant y^(n) = f + b0 u becomes y^(n) = u0, whose
// closed-loop poles all sit at -wc: (s + wc)^n.
//
// Inputs per period: measurement y(k) [the loop's output unit] and reference r(k) [same
// unit]. Output: u(k) [the loop's input unit], clamped. The clamped u is what the observer
// sees next period, so saturation does not wind the disturbance estimate up.
// Non-finite y or r is refused at the door: the previous u is returned and the state is left
// untouched (an unconfigured controller does the same).
//
// The law is ladrc_update, a template over the scalar that the simulator's lane form
// instantiates too (simulation/lanes.hpp): one text for the runtime and every rollout.
//
// Header-only, standard library only, no allocation, no exceptions, no virtual calls.

#include <cmath>

#include "attributes.hpp"
#include "eso.hpp"
#include "ladrc_gains.hpp"
#include "scalar_ops.hpp"

namespace ladrc::control {

// The law of one loop as a period needs it, fixed when the gains are set: the observer, the
// factors kp = wc (n = 1) or wc^2 (n = 2), kd = 2 wc, 1/b0, and the output limits.
template <class T, int Order>
struct LadrcLaw {
  EsoCoefficients<T, Order> observer{};
  T kp{};
  T kd{};
  T inverse_b0{};
  T u_min{};
  T u_max{};
};

// The law of a configured observer under gains g and limits [u_min, u_max] (what
// Ladrc::configure keeps; a simulator rebuilds it from a Ladrc's public configuration).
template <class T, int Order>
LadrcLaw<T, Order> ladrc_law(const Eso<T, Order>& observer, const LadrcGains<T>& g, T u_min, T u_max) {
  return {observer.coefficients(), Order == 1 ? g.wc : g.wc * g.wc, T(2) * g.wc, T(1) / g.b0, u_min, u_max};
}

// One period of the law: measurement y(k), reference r(k) -> clamped u(k), recorded in
// s.u_prev. A period with non-finite y or r, or whose u comes out NaN, is refused: s stays
// as it was and u(k-1) is returned. Written without a branch on a value (the refusal is a
// select, control/scalar_ops.hpp), so that a simulator's lane type instantiates it too.
template <class T, int Order>
T ladrc_update(const LadrcLaw<T, Order>& law, EsoState<T, Order>& s, const T& y, const T& r) noexcept {
  // The estimate is committed only with the period: a state that has overflowed upstream is
  // never kept. Value by value, in place: a select of the whole state as one struct went
  // through memory (a store-forwarding stall that cost the scalar loop a quarter of its speed).
  const std::array<T, Order + 1> z = eso_estimate(law.observer, s, y);
  T u0 = law.kp * (r - z[0]);
  if constexpr (Order == 2) u0 -= law.kd * z[1];
  const T u = clamp((u0 - z[Order]) * law.inverse_b0, law.u_min, law.u_max);
  const auto ok = all_true(all_finite(y, r), u == u);
  for (int i = 0; i <= Order; ++i) s.z[i] = select(ok, z[i], s.z[i]);
  s.y_prev = select(ok, y, s.y_prev);
  s.u_prev = select(ok, u, s.u_prev);
  return s.u_prev;
}

template <class T, int Order>
class Ladrc {
 public:
  using Observer = Eso<T, Order>;
  using State = EsoState<T, Order>;
  using Law = LadrcLaw<T, Order>;

  // Returns false, keeping the previous configuration, when a gain or Ts is non-finite or
  // <= 0, or when !(u_min < u_max) (infinite limits are allowed: no clamp on that side).
  LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
  bool configure(const LadrcGains<T>& gains, T sample_time, T u_min, T u_max,
                 EsoDiscretisation discretisation = EsoDiscretisation::kZeroOrderHold) {
    if (!(std::isfinite(gains.wc) && gains.wc > T(0))) return false;
    if (!(u_min < u_max) || std::isnan(u_min) || std::isnan(u_max)) return false;
    Observer eso;
    if (!eso.configure(gains.b0, gains.w0, sample_time, discretisation)) return false;
    eso_ = eso;
    gains_ = gains;
    law_ = ladrc_law(eso, gains, u_min, u_max);
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  const Observer& observer() const { return eso_; }
  const LadrcGains<T>& gains() const { return gains_; }
  T u_min() const { return law_.u_min; }
  T u_max() const { return law_.u_max; }

  // Observer consistent with an equilibrium at y0 (rate dy0 for Order 2) under input u_eq.
  State initial_state(T y0, T dy0, T u_eq) const noexcept { return eso_.initial_state(y0, dy0, u_eq); }

  // One period: measurement y(k), reference r(k) -> clamped u(k), recorded in s.u_prev
  // (ladrc_update above). An unconfigured loop returns s.u_prev and keeps s.
  T step(State& s, T y, T r) const noexcept {
    if (!configured_) return s.u_prev;
    return ladrc_update(law_, s, y, r);
  }

 private:
  Observer eso_{};
  LadrcGains<T> gains_{};
  Law law_{};
  bool configured_ = false;
};

}  // namespace ladrc::control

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
// Header-only, standard library only, no allocation, no exceptions, no virtual calls.

#include <algorithm>
#include <cmath>

#include "attributes.hpp"
#include "eso.hpp"
#include "ladrc_gains.hpp"

namespace ladrc::control {

template <class T, int Order>
class Ladrc {
 public:
  using Observer = Eso<T, Order>;
  using State = EsoState<T, Order>;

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
    u_min_ = u_min;
    u_max_ = u_max;
    inv_b0_ = T(1) / gains.b0;
    kp_ = Order == 1 ? gains.wc : gains.wc * gains.wc;
    kd_ = T(2) * gains.wc;
    configured_ = true;
    return true;
  }

  bool configured() const { return configured_; }
  const Observer& observer() const { return eso_; }
  const LadrcGains<T>& gains() const { return gains_; }
  T u_min() const { return u_min_; }
  T u_max() const { return u_max_; }
  // The law's precomputed factors: kp = wc (n = 1) or wc^2 (n = 2), kd = 2 wc, 1 / b0.
  T kp() const { return kp_; }
  T kd() const { return kd_; }
  T inverse_b0() const { return inv_b0_; }

  // Observer consistent with an equilibrium at y0 (rate dy0 for Order 2) under input u_eq.
  State initial_state(T y0, T dy0, T u_eq) const noexcept { return eso_.initial_state(y0, dy0, u_eq); }

  // One period: measurement y(k), reference r(k) -> clamped u(k), recorded in s.u_prev.
  T step(State& s, T y, T r) const noexcept {
    if (!configured_ || !std::isfinite(y) || !std::isfinite(r)) return s.u_prev;
    // Work on a copy so that a state which has overflowed upstream cannot be committed.
    State next = s;
    eso_.step(next, y);
    const auto& z = next.z;
    T u0 = kp_ * (r - z[0]);
    if constexpr (Order == 2) u0 -= kd_ * z[1];
    const T u = std::clamp((u0 - z[Order]) * inv_b0_, u_min_, u_max_);
    if (std::isnan(u)) return s.u_prev;
    Observer::record_input(next, u);
    s = next;
    return u;
  }

 private:
  Observer eso_{};
  LadrcGains<T> gains_{};
  T u_min_{};
  T u_max_{};
  T inv_b0_{};
  T kp_{};
  T kd_{};
  bool configured_ = false;
};

}  // namespace ladrc::control

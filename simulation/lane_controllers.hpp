#pragma once
// The cascade and the fault processor of a lane group (simulation/batched_rollout.cpp): the
// runtime's own laws (control/ladrc_cascade.hpp's ladrc_cascade_update over ladrc_update,
// control/fault_processor.hpp's fault_processor_update) instantiated with lanes::Lanes, and
// the bookkeeping that moves each rollout's gains and state into its lane. Nothing here
// computes a control law; a lane gives the bits of the scalar runtime because it runs the
// same template text.

#include <array>

#include "control/fault_processor.hpp"
#include "control/ladrc_cascade.hpp"
#include "simulation/lanes.hpp"

namespace ladrc::simulation::lanes {

// f(a_value, b_value) for every value of a lane struct a and its counterpart in b, a struct
// of the same template over another value type (or a itself). With f = set lane l from b
// this loads a rollout into a lane; with b = a and f = copy lane i to lane j it shadows.
template <class F, class B>
void each_value(const F& f, control::Measurement<Lanes>& a, const control::Measurement<B>& b) {
  for (int i = 0; i < 12; ++i) f(a.*control::kMeasurementSignals<Lanes>[i], b.*control::kMeasurementSignals<B>[i]);
}
template <class F, class B, int Order>
void each_value(const F& f, control::EsoState<Lanes, Order>& a, const control::EsoState<B, Order>& b) {
  for (int i = 0; i <= Order; ++i) f(a.z[i], b.z[i]);
  f(a.u_prev, b.u_prev);
  f(a.y_prev, b.y_prev);
}
template <class F, class B, int Order>
void each_value(const F& f, control::LadrcLaw<Lanes, Order>& a, const control::LadrcLaw<B, Order>& b) {
  f(a.observer.b0, b.observer.b0);
  f(a.observer.sample_time, b.observer.sample_time);
  for (int i = 0; i <= Order; ++i) f(a.observer.correction[i], b.observer.correction[i]);
  for (auto [x, y] : {std::pair{&a.kp, &b.kp}, std::pair{&a.kd, &b.kd}, std::pair{&a.inverse_b0, &b.inverse_b0},
                      std::pair{&a.u_min, &b.u_min}, std::pair{&a.u_max, &b.u_max}}) {
    f(*x, *y);
  }
}
template <class F, class B>
void each_value(const F& f, control::FaultProcessorState<Lanes>& a, const control::FaultProcessorState<B>& b) {
  for (int i = 0; i < 12; ++i) {
    f(a.y_prev.*control::kMeasurementSignals<Lanes>[i], b.y_prev.*control::kMeasurementSignals<B>[i]);
  }
  for (int j = 0; j < 4; ++j) {
    f(a.realised_prev[j], b.realised_prev[j]);
    f(a.deficit[j], b.deficit[j]);
    f(a.deficit_raw[j], b.deficit_raw[j]);
  }
  f(a.primed, b.primed);
}
template <class F, class B>
void each_value(const F& f, control::LadrcCascadeState<Lanes>& a, const control::LadrcCascadeState<B>& b) {
  for (int i = 0; i < 6; ++i) each_value(f, a.translation[i], b.translation[i]);
  for (int i = 0; i < 3; ++i) each_value(f, a.attitude[i], b.attitude[i]);
}

// Lane l of a takes the value of the scalar struct b.
template <class A, class B>
void set_lane(A& a, int l, const B& b) {
  each_value([l](auto& lane, const auto& v) { lane.set(l, v); }, a, b);
}
// Lane `to` of a takes lane `from`'s value.
template <class A>
void copy_lane(A& a, int from, int to) {
  each_value([from, to](auto& lane, const auto&) { lane.set(to, lane[from]); }, a, a);
}

// control::LadrcCascade<double> per lane: each lane's nine loop laws, rebuilt from that
// cascade's public configuration (control::ladrc_law), and the nine observer states.
struct CascadeLanes {
  using Cascade = control::LadrcCascade<double>;
  std::array<control::LadrcLaw<Lanes, 1>, 6> first;   // x, y, z, vx, vy, vz
  std::array<control::LadrcLaw<Lanes, 2>, 3> second;  // theta, phi, psi
  control::LadrcCascadeState<Lanes> state;

  void set_params(int l, const Cascade& c) {
    for (const control::Loop loop : control::kAllLoops) {
      if (control::loop_order(loop) == 1) {
        set_law(first[control::loop_index(loop)], l, c.loop1(loop));
      } else {
        set_law(second[Cascade::attitude_slot(loop)], l, c.loop2(loop));
      }
    }
  }

  // One period of every lane (control::ladrc_cascade_update on the lanes' laws and states).
  control::CascadeCommand<Lanes> step(const control::Measurement<Lanes>& y, const control::Setpoint<Lanes>& r) {
    using control::Loop;
    const Lanes yaw_estimate = state.attitude[Cascade::attitude_slot(Loop::kPsi)].z[0];
    return control::ladrc_cascade_update(y, r, yaw_estimate, [this](auto loop, const Lanes& yl, const Lanes& rl) {
      constexpr Loop which = decltype(loop)::value;
      if constexpr (control::loop_order(which) == 1) {
        constexpr int i = control::loop_index(which);
        return control::ladrc_update(first[i], state.translation[i], yl, rl);
      } else {
        constexpr int i = Cascade::attitude_slot(which);
        return control::ladrc_update(second[i], state.attitude[i], yl, rl);
      }
    });
  }

 private:
  template <int Order>
  static void set_law(control::LadrcLaw<Lanes, Order>& law, int l, const control::Ladrc<double, Order>& loop) {
    const control::LadrcLaw<double, Order> scalar =
        control::ladrc_law(loop.observer(), loop.gains(), loop.u_min(), loop.u_max());
    set_lane(law, l, scalar);
    // One discretisation for the group: lanes_support admits zero-order-hold observers only.
    law.observer.discretisation = scalar.observer.discretisation;
  }
};

}  // namespace ladrc::simulation::lanes

#pragma once
// One closed-loop flight of a prepared scenario: measure (true state + noise), run the
// cascade, allocate to rotors, hold over the period, integrate. Templated on the controller
// and on a recorder so the loop has no virtual call; it allocates nothing.
//
// Per control period k, t = k Ts, with measurement delay d (docs/model.md, "Motors and delay"):
//   y_k = x_k + n_k                         measurement (noise table row k)
//   v_k = y_{max(k-d, 0)}                   what the controller sees (v_k = y_k when d = 0)
//   U_k = cascade(v_k, r(t_k))              LADRC or PID, state advanced in place
//   UA_k = TDC(v_k, U_k)                    fault processor if the scenario enables it
//                                           (control/fault_processor.hpp), else UA_k = U_k
//   s_k = clamp(P_A^-1 UA_k, w_min^2, w_max^2)  inverse mixer with the nominal geometry
//   w_k = sqrt(s_k), alpha_k = alpha(t_k)   commanded speeds and effectiveness held on [t_k, t_k+Ts)
//   x_{k+1} = RK4(x_k, w_k, alpha_k)        the true plant; with motor lag
//   (x, wa)_{k+1} = RK4((x, wa)_k, w_k, alpha_k)  the actual rotor speeds wa integrated too
// then the divergence guard on x_{k+1}. A period whose commands are not finite is not flown:
// the flight ends at t_k as diverged (divergence_check.hpp).

#include <array>
#include <cmath>

#include "control/fault_processor.hpp"
#include "control/measurement.hpp"
#include "simulation/divergence_check.hpp"
#include "simulation/measurement_delay.hpp"
#include "simulation/metrics_accumulator.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/rotor_allocation.hpp"

namespace ladrc::simulation {

// What a recorder sees each period; references valid for the duration of the call only.
template <class ControllerState>
struct PeriodRecord {
  int k;
  double t;
  const plant::StateVector& state;                  // x_k, true
  const control::Measurement<double>& measurement;  // what the controller acted on: y_{k-d}
  const ChannelValues& references;
  const control::CascadeCommand<double>& command;
  const plant::RotorVector& rotor_speeds;  // w_k, commanded after the clamp, held over the period
  const plant::RotorVector& effectiveness;
  const ControllerState& controller_state;
  // What went to the mixer: the fault processor's U_A, or the cascade's U when it is off.
  const std::array<double, 4>& mixer_command;
  // wa_k, the rotors' actual speeds at t_k: rotor_speeds when the motors do not lag.
  const plant::RotorVector& actual_rotor_speeds;
};

struct NullRecorder {
  template <class Record>
  void record(const Record&) {}
};

// The period's references as a cascade's setpoint, in the value type V of its loops (every
// lane of a lane group flies the same references).
template <class V = double>
inline control::Setpoint<V> setpoint_from(const Scenario& s, const ChannelValues& r) {
  control::Setpoint<V> sp;
  sp.x = V(r[static_cast<int>(Channel::kX)]);
  sp.y = V(r[static_cast<int>(Channel::kY)]);
  sp.z = V(r[static_cast<int>(Channel::kZ)]);
  sp.psi = V(r[static_cast<int>(Channel::kPsi)]);
  sp.attitude_mode = s.attitude_mode;
  sp.phi = V(r[static_cast<int>(Channel::kPhi)]);
  sp.theta = V(r[static_cast<int>(Channel::kTheta)]);
  return sp;
}

// What the metrics of a flight of p are measured against (simulation/rollout_metrics.hpp).
inline MetricScales metric_scales(const PreparedScenario& p) {
  return {p.nominal.sample_time, p.hover_rotor_speed, p.tilt_limit};
}

template <class Controller, class Recorder = NullRecorder>
RolloutMetrics fly(const PreparedScenario& p, const Controller& controller, Recorder&& recorder = Recorder{}) {
  const Scenario& s = p.scenario;
  const double ts = p.nominal.sample_time;
  MetricsAccumulator metrics(s, p.events, metric_scales(p));
  const bool lagged = p.plant.motors_lag();

  plant::StateVector x = s.initial_state;
  std::array<double, 4> wa;  // actual rotor speeds, integrated when the motors lag
  wa.fill(p.plant.initial_rotor_speed());
  control::Measurement<double> y{};
  MeasurementDelay<control::Measurement<double>> past(p.plant.params().measurement_delay);
  auto measure = [&](int k) {
    const bool noisy = !p.noise.empty();
    const double* n = noisy ? p.noise.at(k) : nullptr;
    std::array<double, plant::kStateSize> measured;
    for (int i = 0; i < plant::kStateSize; ++i) measured[i] = noisy ? x[i] + n[i] : x[i];
    y = control::measurement_from_state(measured);
    past.store(k, y);
  };
  measure(0);
  auto controller_state = controller.initial_state(y);
  // The processor is controller-agnostic: it acts on the command vector of either cascade.
  const bool processed = p.fault_processor.configured();
  control::FaultProcessorState<double> processor_state{};
  if (processed) {
    processor_state = p.fault_processor.initial_state(y, {p.nominal.mass * p.nominal.gravity, 0.0, 0.0, 0.0});
  }

  ChannelValues r{}, truth{};
  plant::RotorVector w, alpha, actual;
  for (int k = 0; k < p.steps; ++k) {
    const double t = k * ts;
    if (k > 0) measure(k);
    const control::Measurement<double>& seen = past.seen(k, y);
    r = p.references[static_cast<std::size_t>(k)];
    const control::Setpoint<double> sp = setpoint_from(s, r);
    const control::CascadeCommand<double> command = controller.step(controller_state, seen, sp);

    const std::array<double, 4> mixer_command =
        processed ? p.fault_processor.step(processor_state, seen, command.U) : command.U;
    if (non_finite_command(command, mixer_command)) {
      metrics.diverge(t, DivergenceReason::kNonFinite);
      break;
    }
    const RotorAllocation<double> rotors = allocate_rotors(p.mixer, mixer_command);
    const bool saturated = rotors.saturated;
    for (int i = 0; i < 4; ++i) w[i] = rotors.speeds[i];
    const std::array<double, 4> a = s.faults.effectiveness(t);
    for (int i = 0; i < 4; ++i) alpha[i] = a[i];
    for (int i = 0; i < 4; ++i) actual[i] = lagged ? wa[i] : w[i];

    for (int c = 0; c < kChannelCount; ++c) truth[c] = x[kChannelState[c]];
    metrics.add(t, r, truth, w.data(), saturated);
    recorder.record(PeriodRecord<decltype(controller_state)>{k, t, x, seen, r, command, w, alpha, controller_state,
                                                             mixer_command, actual});

    if (lagged) {
      p.plant.step_lagged(x, wa, t, rotors.speeds, alpha, s.disturbances);
    } else {
      p.plant.step(x, t, p.plant.hold(w, alpha), s.disturbances);
    }
    const double position_ref[3] = {r[0], r[1], r[2]};
    const DivergenceReason reason = check_divergence(s.guard, x, position_ref, s.attitude_mode);
    if (reason != DivergenceReason::kNone) {
      metrics.diverge(t + ts, reason);
      break;
    }
  }
  RolloutMetrics m = metrics.finish();
  for (int i = 0; i < plant::kStateSize; ++i) m.final_state[i] = x[i];
  return m;
}

}  // namespace ladrc::simulation

#include "simulation/batched_rollout.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "simulation/closed_loop.hpp"
#include "simulation/divergence_check.hpp"
#include "simulation/lane_controllers.hpp"
#include "simulation/lanes.hpp"
#include "simulation/measurement_delay.hpp"
#include "simulation/metrics_accumulator.hpp"
#include "simulation/rotor_allocation.hpp"

// One value per lane is a lanes::Lanes (simulation/lanes.hpp): SIMD registers, element-wise
// IEEE operations, explicit selections. Every law of a period -- cascade, fault processor,
// mixer, plant, divergence guard -- is the scalar path's template instantiated with Lanes, so
// each lane performs the scalar path's floating-point operations in the same order and gives
// the same bits. What this file adds is the flight around them: lanes that diverge, shadow
// lanes, and the metrics of step responses whose events all lanes share.

namespace ladrc::simulation {
namespace {

using lanes::Lanes;
using lanes::Mask;
constexpr int N = lanes::kLanes;
static_assert(N == kRolloutLanes, "one lane per rollout of a group");
using LaneState = std::array<Lanes, plant::kStateSize>;

// One lane's figures out of the lane accumulator's, for the per-rollout bookkeeping.
StepProgress lane_of(const StepProgressOf<Lanes>& p, int l) {
  return {p.next_event,   p.active,        p.peak_beyond[l],   p.last_outside[l],  p.inside_now[l],
          p.risen_low[l], p.risen_high[l], p.rise_low_time[l], p.rise_high_time[l]};
}
ErrorIntegrals<double> lane_of(const ErrorIntegrals<Lanes>& e, int l) {
  return {e.iae[l], e.ise[l], e.itae[l], e.itse[l], e.max_abs[l]};
}
FlightTotals<double> lane_of(const FlightTotals<Lanes>& f, int l) {
  return {f.effort[l],
          f.saturated_steps[l],
          f.rotor_step_squares[l],
          f.max_rotor_step[l],
          {f.axis_step_squares[0][l], f.axis_step_squares[1][l], f.axis_step_squares[2][l], f.axis_step_squares[3][l]},
          f.max_abs_phi[l],
          f.max_abs_theta[l],
          f.tilt_excess[l]};
}

struct Workspace {
  explicit Workspace(const PreparedScenario& p)
      : past(p.plant.params().measurement_delay), metrics(p.scenario, p.events, metric_scales(p)) {}

  LaneState x;
  std::array<Lanes, 4> wa;        // actual rotor speeds, integrated when the motors lag
  control::Measurement<Lanes> y;  // measure() writes it in place: the cascade reads it as it is
  MeasurementDelay<control::Measurement<Lanes>> past;
  lanes::CascadeLanes cascade;
  control::FaultProcessorState<Lanes> processor;
  MetricsAccumulatorOf<Lanes> metrics;
  RotorAllocation<Lanes> rotors;
  RolloutMetrics lane_metrics[N];  // the closed steps' figures, and the result once finished
  bool live[N];
  bool dead_now[N];
};

class LaneFlight {
 public:
  LaneFlight(const PreparedScenario& p, std::span<const control::LadrcCascade<double>> cascades, Workspace& ws)
      : p_(p), s_(p.scenario), cascades_(cascades), ws_(ws) {}

  void fly(std::span<RolloutMetrics> out) {
    const int n = static_cast<int>(cascades_.size());
    const bool processed = p_.fault_processor.configured();
    // The processor's constants are the scenario's (its nominal model), the same in every lane.
    const control::FaultProcessorLaw<double> processor =
        processed ? control::fault_processor_law(p_.fault_processor.config()) : control::FaultProcessorLaw<double>{};
    Workspace& w = ws_;
    const bool lagged = p_.plant.motors_lag();
    w.wa.fill(Lanes(p_.plant.initial_rotor_speed()));
    // Lanes past n fly lane 0's gains and are never reported.
    for (int l = 0; l < N; ++l) {
      for (int i = 0; i < plant::kStateSize; ++i) w.x[i].set(l, s_.initial_state[i]);
      w.live[l] = l < n;
      w.dead_now[l] = false;
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(l < n ? l : 0)]);
    }
    measure<true>(0);
    for (int l = 0; l < N; ++l) {
      control::Measurement<double> y0;
      for (int i = 0; i < plant::kStateSize; ++i) {
        y0.*control::kMeasurementSignals<double>[i] = (w.y.*control::kMeasurementSignals<Lanes>[i])[l];
      }
      lanes::set_lane(w.cascade.state, l, cascades_[static_cast<std::size_t>(l < n ? l : 0)].initial_state(y0));
      if (processed) {
        const double hover_thrust = p_.nominal.mass * p_.nominal.gravity;
        lanes::set_lane(w.processor, l, p_.fault_processor.initial_state(y0, {hover_thrust, 0.0, 0.0, 0.0}));
      }
      w.lane_metrics[l] = initial_metrics(s_, p_.events);
    }
    // The paper's model (no lag, no delay) flies a period loop without their branches: the
    // lane period's code must stay as small as it was (docs/benchmarks.md, issue 15).
    if (lagged || w.past.delayed()) {
      fly_periods<true>(n, processor, out);
    } else {
      fly_periods<false>(n, processor, out);
    }
    for (int l = 0; l < n; ++l) {
      if (w.live[l]) finish_lane(l, out);
    }
  }

 private:
  // The periods of the flight; kRealism: the motors may lag or the measurements be delayed.
  template <bool kRealism>
  void fly_periods(int n, const control::FaultProcessorLaw<double>& processor, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    const double ts = p_.nominal.sample_time;
    const bool processed = p_.fault_processor.configured();
    const bool lagged = kRealism && p_.plant.motors_lag();
    int live = n;
    for (int k = 0; k < p_.steps && live > 0; ++k) {
      const double t = k * ts;
      if (k > 0) measure<kRealism>(k);
      const control::Measurement<Lanes>& y = kRealism ? w.past.seen(k, w.y) : w.y;
      const ChannelValues& r = p_.references[static_cast<std::size_t>(k)];
      const control::CascadeCommand<Lanes> command = w.cascade.step(y, setpoint_from<Lanes>(s_, r));
      const std::array<Lanes, 4> mixer_command =
          processed ? control::fault_processor_update(processor, w.processor, y, command.U) : command.U;
      if (const Mask bad = non_finite_command(command, mixer_command); bad.any())
        live -= end_non_finite_lanes(t, bad, out);
      w.rotors = allocate_rotors(p_.mixer, mixer_command);
      const std::array<double, 4> a = s_.faults.effectiveness(t);
      const plant::RotorVector alpha(a[0], a[1], a[2], a[3]);
      add_metrics(t, r);
      if (lagged) {
        p_.plant.step_lagged(w.x, w.wa, t, w.rotors.speeds, alpha, s_.disturbances);
      } else {
        p_.plant.step(w.x, t, p_.plant.hold(w.rotors.speeds, alpha), s_.disturbances);
      }
      live -= check_divergence_lanes(t + ts, r, out);
    }
  }

 private:
  template <bool kRealism>
  void measure(int k) {
    Workspace& w = ws_;
    const double* noise = p_.noise.empty() ? nullptr : p_.noise.at(k);
    for (int i = 0; i < plant::kStateSize; ++i) {
      w.y.*control::kMeasurementSignals<Lanes>[i] = noise ? w.x[i] + noise[i] : w.x[i];
    }
    if (kRealism) w.past.store(k, w.y);
  }

  // MetricsAccumulator::add for every lane on x_k (before the plant step); a step that ends
  // is folded into each live lane's figures.
  void add_metrics(double t, const ChannelValues& r) {
    Workspace& w = ws_;
    std::array<Lanes, kChannelCount> y;
    for (int c = 0; c < kChannelCount; ++c) y[c] = w.x[kChannelState[c]];
    const double ts = p_.nominal.sample_time;
    w.metrics.add(t, r, y, w.rotors.speeds, w.rotors.saturated, [&](int c, const StepProgressOf<Lanes>& p) {
      for (int l = 0; l < N; ++l) {
        if (w.live[l]) close_step(p_.events[c], lane_of(p, l), ts, w.lane_metrics[l].channels[c]);
      }
    });
  }

  // The divergence guard on every lane; a live lane that diverged is finished with the
  // scalar guard's reason and then shadows a live lane. Returns how many lanes died.
  int check_divergence_lanes(double t_end, const ChannelValues& r, std::span<RolloutMetrics> out) {
    const double position_ref[3] = {r[0], r[1], r[2]};
    const DivergenceFlags<Mask> f = divergence_flags(s_.guard, ws_.x, position_ref, s_.attitude_mode);
    const Mask dead = f.any();
    if (!dead.any()) return 0;  // dead_now is read only by shadow_dead_lanes, after end_lanes
    const int died = end_lanes(dead, t_end, out, [&](int l) {
      return first_reason(f.non_finite[l], f.tilt[l], f.ground_impact[l], f.runaway[l], f.spin[l]);
    });
    shadow_dead_lanes();
    return died;
  }

  // The scalar loop's end of a flight whose commands are not finite: before period k is
  // recorded, at t_k. The lanes then shadow live ones like lanes the guard stopped.
  int end_non_finite_lanes(double t, const Mask& bad, std::span<RolloutMetrics> out) {
    const int died = end_lanes(bad, t, out, [](int) { return DivergenceReason::kNonFinite; });
    shadow_dead_lanes();
    return died;
  }

  // Marks the lanes of `dead` dead now and finishes the live ones among them as diverged at
  // t, for the reason reason_of(lane). Returns how many live lanes ended.
  template <class ReasonOf>
  int end_lanes(const Mask& dead, double t, std::span<RolloutMetrics> out, ReasonOf&& reason_of) {
    Workspace& w = ws_;
    int died = 0;
    for (int l = 0; l < N; ++l) {
      w.dead_now[l] = dead[l];
      if (!(w.dead_now[l] && w.live[l])) continue;
      RolloutMetrics& m = w.lane_metrics[l];
      m.diverged = true;
      m.reason = reason_of(l);
      m.divergence_time = t;
      finish_lane(l, out);
      w.live[l] = false;
      ++died;
    }
    return died;
  }

  // Lanes that have tripped the guard (just now, or padding and shadow lanes tripping with
  // their source) take over a live lane's gains and state.
  void shadow_dead_lanes() {
    Workspace& w = ws_;
    int source = -1;
    for (int l = 0; l < N && source < 0; ++l) {
      if (w.live[l]) source = l;
    }
    if (source < 0) return;  // the flight ends
    for (int l = 0; l < N; ++l) {
      if (!w.dead_now[l]) continue;
      for (Lanes& v : w.x) v.set(l, v[source]);
      for (Lanes& v : w.wa) v.set(l, v[source]);
      w.past.for_each_slot([&](control::Measurement<Lanes>& slot) { lanes::copy_lane(slot, source, l); });
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(source)]);
      lanes::copy_lane(w.cascade.state, source, l);
      lanes::copy_lane(w.processor, source, l);
    }
  }

  // MetricsAccumulator::finish for lane l into out[l] (the divergence fields already set).
  void finish_lane(int l, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    RolloutMetrics& m = w.lane_metrics[l];
    const MetricsAccumulatorOf<Lanes>& lanes = w.metrics;
    const double ts = p_.nominal.sample_time;
    m.steps = lanes.steps();
    for (int c = 0; c < kChannelCount; ++c) {
      ChannelMetrics& ch = m.channels[c];
      if (ch.tracked) set_error_integrals(lane_of(lanes.errors(c), l), ch);
      finish_channel(p_.events[c], lane_of(lanes.progress(c), l), ts, m.steps, ch);
    }
    finish_totals(lane_of(lanes.totals(), l), metric_scales(p_), m);
    for (int i = 0; i < plant::kStateSize; ++i) m.final_state[i] = w.x[i][l];
    out[static_cast<std::size_t>(l)] = m;
  }

  const PreparedScenario& p_;
  const Scenario& s_;
  std::span<const control::LadrcCascade<double>> cascades_;
  Workspace& ws_;
};

}  // namespace

bool lanes_support(const PreparedScenario&, const control::LadrcCascade<double>& cascade) {
  return cascade.config().discretisation == control::EsoDiscretisation::kZeroOrderHold;
}

void fly_lanes(const PreparedScenario& p, std::span<const control::LadrcCascade<double>> cascades,
               std::span<RolloutMetrics> out) {
  if (cascades.empty() || cascades.size() > static_cast<std::size_t>(kRolloutLanes) || out.size() < cascades.size())
    throw std::invalid_argument("fly_lanes: 1 to kRolloutLanes cascades and as many outputs");
  for (const auto& c : cascades) {
    if (!lanes_support(p, c)) throw std::invalid_argument("fly_lanes: cascade or scenario not supported in lanes");
  }
  // About 34 kB (13 of them the delay ring): on the stack, so that flying allocates nothing.
  Workspace ws(p);
  LaneFlight(p, cascades, ws).fly(out);
}

}  // namespace ladrc::simulation

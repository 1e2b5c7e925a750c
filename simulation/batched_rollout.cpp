#include "simulation/batched_rollout.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "simulation/closed_loop.hpp"
#include "simulation/divergence_check.hpp"
#include "simulation/lane_controllers.hpp"
#include "simulation/lanes.hpp"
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

inline Lanes one_where(const Mask& m) { return select(m, Lanes(1.0), Lanes(0.0)); }

// MetricsAccumulator::add per lane for the tracked channels; the step events (shared times)
// are walked once for all lanes.
struct MetricsLanes {
  struct ChannelLanes {
    Lanes iae, ise, itae, itse, max_abs;
    // StepProgress of the active event, per lane.
    Lanes peak, last_outside, rise_low_t, rise_high_t;
    Mask inside, risen_low, risen_high;
    int next_event = 0;
    int active = -1;

    void start_event() {
      peak = Lanes::all(0.0);
      last_outside = Lanes::all(-1.0);
      rise_low_t = rise_high_t = Lanes::all(0.0);
      inside = risen_low = risen_high = Mask::none();
    }
    StepProgress progress(int l) const {
      StepProgress p;
      p.next_event = next_event;
      p.active = active;
      p.peak_beyond = peak[l];
      p.last_outside = last_outside[l];
      p.inside_now = inside[l] != 0;
      p.risen_low = risen_low[l] != 0;
      p.risen_high = risen_high[l] != 0;
      p.rise_low_time = rise_low_t[l];
      p.rise_high_time = rise_high_t[l];
      return p;
    }
  };
  ChannelLanes ch[kChannelCount];
  Lanes effort, saturated;
  int steps = 0;

  void reset() {
    for (ChannelLanes& c : ch) {
      c.iae = c.ise = c.itae = c.itse = c.max_abs = Lanes::all(0.0);
      c.next_event = 0;
      c.active = -1;
      c.start_event();
    }
    effort = saturated = Lanes::all(0.0);
    steps = 0;
  }
};

struct Workspace {
  LaneState x;
  LaneState y;  // the measurement, in the plant's state order
  lanes::CascadeLanes cascade;
  control::FaultProcessorState<Lanes> processor;
  MetricsLanes metrics;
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
    const double ts = p_.nominal.sample_time;
    const int n = static_cast<int>(cascades_.size());
    const bool processed = p_.fault_processor.configured();
    // The processor's constants are the scenario's (its nominal model), the same in every lane.
    const control::FaultProcessorLaw<double> processor =
        processed ? control::fault_processor_law(p_.fault_processor.config()) : control::FaultProcessorLaw<double>{};
    Workspace& w = ws_;
    // Lanes past n fly lane 0's gains and are never reported.
    for (int l = 0; l < N; ++l) {
      for (int i = 0; i < plant::kStateSize; ++i) w.x[i].set(l, s_.initial_state[i]);
      w.live[l] = l < n;
      w.dead_now[l] = false;
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(l < n ? l : 0)]);
    }
    measure(0);
    for (int l = 0; l < N; ++l) {
      std::array<double, plant::kStateSize> measured;
      for (int i = 0; i < plant::kStateSize; ++i) measured[i] = w.y[i][l];
      const control::Measurement<double> y0 = control::measurement_from_state(measured);
      lanes::set_lane(w.cascade.state, l, cascades_[static_cast<std::size_t>(l < n ? l : 0)].initial_state(y0));
      if (processed) {
        const double hover_thrust = p_.nominal.mass * p_.nominal.gravity;
        lanes::set_lane(w.processor, l, p_.fault_processor.initial_state(y0, {hover_thrust, 0.0, 0.0, 0.0}));
      }
      w.lane_metrics[l] = initial_metrics(s_, p_.events);
    }
    w.metrics.reset();
    int live = n;
    for (int k = 0; k < p_.steps && live > 0; ++k) {
      const double t = k * ts;
      if (k > 0) measure(k);
      const control::Measurement<Lanes> y = control::measurement_from_state(w.y);
      const ChannelValues& r = p_.references[static_cast<std::size_t>(k)];
      const control::CascadeCommand<Lanes> command = w.cascade.step(y, setpoint_from<Lanes>(s_, r));
      const std::array<Lanes, 4> mixer_command =
          processed ? control::fault_processor_update(processor, w.processor, y, command.U) : command.U;
      w.rotors = allocate_rotors(p_.mixer, mixer_command);
      const std::array<double, 4> a = s_.faults.effectiveness(t);
      const plant::HeldInputsOf<Lanes> held =
          p_.plant.hold(w.rotors.speeds, plant::RotorVector(a[0], a[1], a[2], a[3]));
      add_metrics(t, r);
      p_.plant.step(w.x, t, held, s_.disturbances);
      live -= check_divergence_lanes(t + ts, r, out);
    }
    for (int l = 0; l < n; ++l) {
      if (w.live[l]) finish_lane(l, out);
    }
  }

 private:
  void measure(int k) {
    Workspace& w = ws_;
    const double* noise = p_.noise.empty() ? nullptr : p_.noise.at(k);
    for (int i = 0; i < plant::kStateSize; ++i) w.y[i] = noise ? w.x[i] + noise[i] : w.x[i];
  }

  // MetricsAccumulator::add on x_k (before the plant step).
  void add_metrics(double t, const ChannelValues& r) {
    Workspace& w = ws_;
    MetricsLanes& m = w.metrics;
    const double dt = p_.nominal.sample_time;
    const MetricOptions& o = s_.metrics;
    for (int c = 0; c < kChannelCount; ++c) {
      if (!w.lane_metrics[0].channels[c].tracked) continue;
      MetricsLanes::ChannelLanes& ch = m.ch[c];
      const Lanes& y = w.x[kChannelState[c]];
      const Lanes e = r[c] - y;
      const Lanes ae = abs(e);
      ch.iae += ae * dt;
      ch.ise += e * e * dt;
      ch.itae += t * ae * dt;
      ch.itse += t * e * e * dt;
      ch.max_abs = max(ch.max_abs, ae);
      const std::vector<StepEvent>& events = p_.events[c];
      if (events.empty()) continue;
      while (ch.next_event < static_cast<int>(events.size()) && t + 1e-9 >= events[ch.next_event].time) {
        for (int l = 0; l < N; ++l) {
          if (w.live[l]) close_step(events, ch.progress(l), dt, w.lane_metrics[l].channels[c]);
        }
        ch.start_event();
        ch.active = ch.next_event;
        ++ch.next_event;
      }
      if (ch.active < 0) continue;
      const StepEvent& ev = events[ch.active];
      const double size = std::abs(ev.to - ev.from);
      const double direction = ev.to > ev.from ? 1.0 : -1.0;
      const Lanes progress = (y - ev.from) * direction;
      ch.peak = max(ch.peak, (y - ev.to) * direction);
      const Mask low_now = ~ch.risen_low & (progress >= o.rise_low * size);
      ch.risen_low |= low_now;
      ch.rise_low_t = select(low_now, Lanes::all(t), ch.rise_low_t);
      const Mask high_now = ~ch.risen_high & (progress >= o.rise_high * size);
      ch.risen_high |= high_now;
      ch.rise_high_t = select(high_now, Lanes::all(t), ch.rise_high_t);
      ch.inside = abs(y - ev.to) <= o.settling_band * size;
      ch.last_outside = select(ch.inside, ch.last_outside, Lanes::all(t));
    }
    const double hover = p_.hover_rotor_speed;
    Lanes effort = Lanes::all(0.0);
    for (int i = 0; i < 4; ++i) {
      const Lanes relative = (w.rotors.speeds[i] - hover) / hover;
      effort += relative * relative;
    }
    m.effort += effort * dt;
    m.saturated += one_where(w.rotors.saturated);
    ++m.steps;
  }

  // The divergence guard on every lane; a live lane that diverged is finished with the
  // scalar guard's reason and then shadows a live lane. Returns how many lanes died.
  int check_divergence_lanes(double t_end, const ChannelValues& r, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    const double position_ref[3] = {r[0], r[1], r[2]};
    const DivergenceFlags<Mask> f = divergence_flags(s_.guard, w.x, position_ref, s_.attitude_mode);
    const Mask dead = f.any();
    int died = 0;
    for (int l = 0; l < N; ++l) {
      w.dead_now[l] = dead[l];
      if (!(w.dead_now[l] && w.live[l])) continue;
      RolloutMetrics& m = w.lane_metrics[l];
      m.diverged = true;
      m.reason = first_reason(f.non_finite[l], f.tilt[l], f.ground_impact[l], f.runaway[l], f.spin[l]);
      m.divergence_time = t_end;
      finish_lane(l, out);
      w.live[l] = false;
      ++died;
    }
    if (dead.any()) shadow_dead_lanes();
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
      w.cascade.set_params(l, cascades_[static_cast<std::size_t>(source)]);
      lanes::copy_lane(w.cascade.state, source, l);
      lanes::copy_lane(w.processor, source, l);
    }
  }

  // MetricsAccumulator::finish for lane l into out[l] (the divergence fields already set).
  void finish_lane(int l, std::span<RolloutMetrics> out) {
    Workspace& w = ws_;
    RolloutMetrics& m = w.lane_metrics[l];
    const MetricsLanes& lanes = w.metrics;
    const double ts = p_.nominal.sample_time;
    m.steps = lanes.steps;
    m.effort = lanes.effort[l];
    for (int c = 0; c < kChannelCount; ++c) {
      ChannelMetrics& ch = m.channels[c];
      const MetricsLanes::ChannelLanes& lc = lanes.ch[c];
      if (ch.tracked) {
        ch.iae = lc.iae[l];
        ch.ise = lc.ise[l];
        ch.itae = lc.itae[l];
        ch.itse = lc.itse[l];
        ch.max_abs_error = lc.max_abs[l];
      }
      finish_channel(p_.events[c], lc.progress(l), ts, m.steps, ch);
    }
    finish_totals(static_cast<int>(lanes.saturated[l]), ts, m);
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
  // About 20 kB: on the stack, so that flying allocates nothing.
  Workspace ws;
  LaneFlight(p, cascades, ws).fly(out);
}

}  // namespace ladrc::simulation

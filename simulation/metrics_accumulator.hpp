#pragma once
// Builds RolloutMetrics online, one control period at a time, so a rollout never stores its
// trajectory. Step events are precomputed per channel; the accumulator only walks them.
//
// The per-period arithmetic -- error integrals, step tracking, effort, saturation, rotor
// steps, attitude beyond the tilt limit -- is MetricsAccumulatorOf<V>, a template over the
// value type: double for one rollout (MetricsAccumulator below), lanes::Lanes for a lane
// group (simulation/batched_rollout.cpp), where the event walk is shared because every lane
// flies the same references. A lane's numbers are then the scalar accumulator's bit for bit.

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "control/mixer.hpp"
#include "control/scalar_ops.hpp"
#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

using ChannelValues = std::array<double, kChannelCount>;

// The constants of the controller's nominal model that the figures are measured against.
struct MetricScales {
  double sample_time = 0.0;        // Ts [s]: the rectangle width of every integral
  double hover_rotor_speed = 0.0;  // w_hover [rad/s]: effort's reference speed
  double tilt_limit = 0.0;         // L [rad]: tilt_excess counts |phi|, |theta| beyond it
};

// How far one channel has come through its current step event, per value type V.
template <class V>
struct StepProgressOf {
  int next_event = 0;        // index of the next event to start
  int active = -1;           // event being measured, -1 before the first
  V peak_beyond = V(0.0);    // largest excursion past the new level, in the step's direction
  V last_outside = V(-1.0);  // last time outside the settling band
  control::MaskOf<V> inside_now = control::MaskOf<V>(false);
  control::MaskOf<V> risen_low = control::MaskOf<V>(false), risen_high = control::MaskOf<V>(false);
  V rise_low_time = V(0.0), rise_high_time = V(0.0);
};
using StepProgress = StepProgressOf<double>;

// The integral criteria of one channel so far (ChannelMetrics's iae ... max_abs_error).
template <class V>
struct ErrorIntegrals {
  V iae = V(0.0), ise = V(0.0), itae = V(0.0), itse = V(0.0), max_abs = V(0.0);
};

// The whole-flight sums so far, which finish_totals turns into RolloutMetrics's figures.
template <class V>
struct FlightTotals {
  V effort = V(0.0);                               // sum_k sum_i ((w_i - w_hover) / w_hover)^2 Ts
  V saturated_steps = V(0.0);                      // periods with a clamped rotor
  V rotor_step_squares = V(0.0);                   // sum_{k>=1} sum_i (w_i(k) - w_i(k-1))^2 [rad^2/s^2]
  V max_rotor_step = V(0.0);                       // [rad/s]
  std::array<V, 4> axis_step_squares{};            // sum_{k>=1} a_axis(k)^2 per command axis [rad^2/s^2]
  V max_abs_phi = V(0.0), max_abs_theta = V(0.0);  // [rad]
  V tilt_excess = V(0.0);                          // [rad s]
};

// The parts of the bookkeeping done per rollout once a step or the flight ends, shared by
// the scalar accumulator and the lane flight so that both end in the same numbers.
//   close_step: folds the finished step p (of events[p.active]) into ch's worst-of figures.
//   finish_channel: closes the last step, marks steps never reached as unsettled, sets the
//     RMS error over `steps` periods.
//   finish_totals: flown time, effort, saturation fraction, rotor steps, attitude figures
//     (m.steps already set).
void close_step(const std::vector<StepEvent>& events, const StepProgress& p, double ts, ChannelMetrics& ch);
void finish_channel(const std::vector<StepEvent>& events, const StepProgress& p, double ts, int steps,
                    ChannelMetrics& ch);
void finish_totals(const FlightTotals<double>& totals, const MetricScales& scales, RolloutMetrics& m);
// A fresh RolloutMetrics for the scenario: tracked flags, step counts, worst-of starts.
RolloutMetrics initial_metrics(const Scenario& scenario,
                               const std::array<std::vector<StepEvent>, kChannelCount>& events);

template <class V>
class MetricsAccumulatorOf {
 public:
  using Mask = control::MaskOf<V>;
  using Events = std::array<std::vector<StepEvent>, kChannelCount>;

  // `events` must outlive the accumulator (they live in the prepared scenario).
  MetricsAccumulatorOf(const Scenario& scenario, const Events& events, const MetricScales& scales)
      : events_(events), options_(scenario.metrics), scales_(scales) {
    for (int c = 0; c < kChannelCount; ++c) {
      tracked_[c] = scenario.tracked(static_cast<Channel>(c));
      active_[c].next_time = events[c].empty() ? std::numeric_limits<double>::infinity() : events[c][0].time;
    }
  }

  // Control period at time t: references r and true values y per channel (phi and theta are
  // channels, so y carries the true attitude whether or not they are tracked), the applied
  // rotor speeds [rad/s], and whether any rotor command was clamped. When a channel's step
  // ends, close(c, progress) folds it into the rollout's (or each lane's) figures.
  template <class Close>
  void add(double t, const ChannelValues& r, const std::array<V, kChannelCount>& y,
           const std::array<V, 4>& rotor_speeds, const Mask& saturated, Close&& close) {
    using control::max;
    using control::select;
    using std::abs;
    const double dt = scales_.sample_time;
    for (int c = 0; c < kChannelCount; ++c) {
      // Untracked channels are never scored or reported (x, y in attitude mode, ...).
      if (!tracked_[c]) continue;
      ErrorIntegrals<V>& s = errors_[c];
      const V e = r[c] - y[c];
      const V ae = abs(e);
      s.iae += ae * dt;
      s.ise += e * e * dt;
      s.itae += t * ae * dt;
      s.itse += t * e * e * dt;
      s.max_abs = max(s.max_abs, ae);
      // A sample at or after an event's time starts it (and ends the one before).
      while (t + 1e-9 >= active_[c].next_time) {
        close(c, progress_[c]);
        start_event(c);
      }
      StepProgressOf<V>& p = progress_[c];
      if (p.active < 0) continue;
      const ActiveStep& a = active_[c];
      const V progress = (y[c] - a.from) * a.direction;
      p.peak_beyond = max(p.peak_beyond, (y[c] - a.to) * a.direction);
      const Mask low_now = (!p.risen_low) & (progress >= a.rise_low);
      p.risen_low = p.risen_low | low_now;
      p.rise_low_time = select(low_now, V(t), p.rise_low_time);
      const Mask high_now = (!p.risen_high) & (progress >= a.rise_high);
      p.risen_high = p.risen_high | high_now;
      p.rise_high_time = select(high_now, V(t), p.rise_high_time);
      p.inside_now = abs(y[c] - a.to) <= a.band;
      p.last_outside = select(p.inside_now, p.last_outside, V(t));
    }
    FlightTotals<V>& f = totals_;
    V effort = V(0.0);
    for (int i = 0; i < 4; ++i) {
      const V relative = (rotor_speeds[i] - scales_.hover_rotor_speed) / scales_.hover_rotor_speed;
      effort += relative * relative;
    }
    f.effort += effort * dt;
    f.saturated_steps += select(saturated, V(1.0), V(0.0));
    // The first period has no predecessor: its change is not counted (RolloutMetrics).
    if (steps_ > 0) {
      V squares = V(0.0);
      std::array<V, 4> steps;
      for (int i = 0; i < 4; ++i) {
        steps[i] = rotor_speeds[i] - previous_speeds_[i];
        squares += steps[i] * steps[i];
        f.max_rotor_step = max(f.max_rotor_step, abs(steps[i]));
      }
      f.rotor_step_squares += squares;
      for (int k = 0; k < control::kCommandAxes; ++k) {
        const std::array<double, 4>& sign = control::kAxisSigns[k];
        const V part = (sign[0] * steps[0] + sign[1] * steps[1] + sign[2] * steps[2] + sign[3] * steps[3]) * 0.25;
        f.axis_step_squares[k] += part * part;
      }
    }
    previous_speeds_ = rotor_speeds;
    const V phi = abs(y[static_cast<int>(Channel::kPhi)]);
    const V theta = abs(y[static_cast<int>(Channel::kTheta)]);
    f.max_abs_phi = max(f.max_abs_phi, phi);
    f.max_abs_theta = max(f.max_abs_theta, theta);
    const double limit = scales_.tilt_limit;
    f.tilt_excess += (max(V(0.0), phi - limit) + max(V(0.0), theta - limit)) * dt;
    ++steps_;
  }

  bool tracked(int c) const { return tracked_[c]; }
  const ErrorIntegrals<V>& errors(int c) const { return errors_[c]; }
  const StepProgressOf<V>& progress(int c) const { return progress_[c]; }
  const FlightTotals<V>& totals() const { return totals_; }
  const MetricScales& scales() const { return scales_; }
  int steps() const { return steps_; }

 private:
  // What add() needs of a channel's current step each period, computed when the step starts,
  // and when the next one starts (+inf when none is left).
  struct ActiveStep {
    double from = 0.0, to = 0.0, direction = 1.0;
    double rise_low = 0.0, rise_high = 0.0, band = 0.0;  // fractions times |step|
    double next_time = 0.0;
  };

  void start_event(int c) {
    StepProgressOf<V>& p = progress_[c];
    const std::vector<StepEvent>& events = events_[c];
    p = StepProgressOf<V>{p.next_event + 1, p.next_event};
    const StepEvent& ev = events[p.active];
    const double size = std::abs(ev.to - ev.from);
    ActiveStep& a = active_[c];
    a.from = ev.from;
    a.to = ev.to;
    a.direction = ev.to > ev.from ? 1.0 : -1.0;
    a.rise_low = options_.rise_low * size;
    a.rise_high = options_.rise_high * size;
    a.band = options_.settling_band * size;
    a.next_time = p.next_event < static_cast<int>(events.size()) ? events[p.next_event].time
                                                                 : std::numeric_limits<double>::infinity();
  }

  const Events& events_;
  MetricOptions options_;
  MetricScales scales_;
  std::array<bool, kChannelCount> tracked_{};
  std::array<ErrorIntegrals<V>, kChannelCount> errors_{};
  std::array<StepProgressOf<V>, kChannelCount> progress_{};
  std::array<ActiveStep, kChannelCount> active_{};
  FlightTotals<V> totals_{};
  std::array<V, 4> previous_speeds_{};  // w_i(k-1), valid once steps_ > 0
  int steps_ = 0;
};

// One rollout's accumulator.
class MetricsAccumulator {
 public:
  // `events` must outlive the accumulator (they live in the prepared scenario).
  MetricsAccumulator(const Scenario& scenario, const std::array<std::vector<StepEvent>, kChannelCount>& events,
                     const MetricScales& scales);

  // Control period at time t: references r and true values y per channel, the applied
  // rotor speeds [rad/s], and whether any rotor command was clamped.
  void add(double t, const ChannelValues& r, const ChannelValues& y, const double* rotor_speeds, bool saturated);
  void diverge(double t, DivergenceReason reason);
  RolloutMetrics finish();

 private:
  MetricsAccumulatorOf<double> periods_;
  const std::array<std::vector<StepEvent>, kChannelCount>& events_;
  RolloutMetrics m_;
};

// The figures of one channel's integrals into ch (tracked channels only).
void set_error_integrals(const ErrorIntegrals<double>& s, ChannelMetrics& ch);

}  // namespace ladrc::simulation

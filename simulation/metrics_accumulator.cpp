#include "simulation/metrics_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ladrc::simulation {

RolloutMetrics initial_metrics(const Scenario& scenario,
                               const std::array<std::vector<StepEvent>, kChannelCount>& events) {
  RolloutMetrics m;
  m.duration = scenario.duration;
  for (int c = 0; c < kChannelCount; ++c) {
    ChannelMetrics& ch = m.channels[c];
    ch.tracked = scenario.tracked(static_cast<Channel>(c));
    ch.step_count = static_cast<int>(events[c].size());
    // Worst-of over steps starts from the best value; a channel without steps reports 0.
    ch.rise_time = 0.0;
    ch.settling_time = 0.0;
  }
  return m;
}

void close_step(const std::vector<StepEvent>& events, const StepProgress& p, double ts, ChannelMetrics& ch) {
  if (p.active < 0) return;
  const StepEvent& e = events[p.active];
  const double size = std::abs(e.to - e.from);
  ch.overshoot_percent = std::max(ch.overshoot_percent, 100.0 * std::max(0.0, p.peak_beyond) / size);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rise = p.risen_high ? p.rise_high_time - p.rise_low_time : nan;
  ch.rise_time = (std::isnan(rise) || std::isnan(ch.rise_time)) ? nan : std::max(ch.rise_time, rise);
  if (p.inside_now) {
    // Settled at the first sample after the last one outside the band.
    const double settle = p.last_outside < e.time ? 0.0 : p.last_outside + ts - e.time;
    if (!std::isnan(ch.settling_time)) ch.settling_time = std::max(ch.settling_time, settle);
  } else {
    ch.settled = false;
    ch.settling_time = nan;
  }
}

void finish_channel(const std::vector<StepEvent>& events, const StepProgress& p, double ts, int steps,
                    ChannelMetrics& ch) {
  close_step(events, p, ts, ch);
  // Steps the flight never reached (it diverged first) count as unsettled.
  if (p.next_event < static_cast<int>(events.size())) {
    ch.settled = false;
    ch.settling_time = std::numeric_limits<double>::quiet_NaN();
  }
  const double flown = steps * ts;
  ch.rms_error = flown > 0.0 ? std::sqrt(ch.ise / flown) : 0.0;
}

void finish_totals(const FlightTotals<double>& totals, const MetricScales& scales, RolloutMetrics& m) {
  m.flown_time = m.steps * scales.sample_time;
  m.effort = totals.effort;
  m.saturation_fraction = m.steps > 0 ? totals.saturated_steps / m.steps : 0.0;
  const int changes = 4 * (m.steps - 1);
  m.rotor_rate_rms = changes > 0 ? std::sqrt(totals.rotor_step_squares / changes) : 0.0;
  m.max_rotor_step = totals.max_rotor_step;
  for (int k = 0; k < 4; ++k)
    m.rotor_rate_rms_by_axis[k] = m.steps > 1 ? std::sqrt(totals.axis_step_squares[k] / (m.steps - 1)) : 0.0;
  m.max_abs_phi = totals.max_abs_phi;
  m.max_abs_theta = totals.max_abs_theta;
  m.tilt_excess = totals.tilt_excess;
  m.hover_rotor_speed = scales.hover_rotor_speed;
  m.tilt_limit = scales.tilt_limit;
}

void set_error_integrals(const ErrorIntegrals<double>& s, ChannelMetrics& ch) {
  ch.iae = s.iae;
  ch.ise = s.ise;
  ch.itae = s.itae;
  ch.itse = s.itse;
  ch.max_abs_error = s.max_abs;
}

MetricsAccumulator::MetricsAccumulator(const Scenario& scenario,
                                       const std::array<std::vector<StepEvent>, kChannelCount>& events,
                                       const MetricScales& scales)
    : periods_(scenario, events, scales), events_(events), m_(initial_metrics(scenario, events)) {}

void MetricsAccumulator::add(double t, const ChannelValues& r, const ChannelValues& y, const double* rotor_speeds,
                             bool saturated) {
  const std::array<double, 4> speeds = {rotor_speeds[0], rotor_speeds[1], rotor_speeds[2], rotor_speeds[3]};
  periods_.add(t, r, y, speeds, saturated, [this](int c, const StepProgress& p) {
    close_step(events_[c], p, periods_.scales().sample_time, m_.channels[c]);
  });
}

void MetricsAccumulator::diverge(double t, DivergenceReason reason) {
  m_.diverged = true;
  m_.reason = reason;
  m_.divergence_time = t;
}

RolloutMetrics MetricsAccumulator::finish() {
  m_.steps = periods_.steps();
  for (int c = 0; c < kChannelCount; ++c) {
    if (periods_.tracked(c)) set_error_integrals(periods_.errors(c), m_.channels[c]);
    finish_channel(events_[c], periods_.progress(c), periods_.scales().sample_time, m_.steps, m_.channels[c]);
  }
  finish_totals(periods_.totals(), periods_.scales(), m_);
  return m_;
}

}  // namespace ladrc::simulation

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

void finish_totals(int saturated_steps, double ts, RolloutMetrics& m) {
  m.flown_time = m.steps * ts;
  m.saturation_fraction = m.steps > 0 ? static_cast<double>(saturated_steps) / m.steps : 0.0;
}

MetricsAccumulator::MetricsAccumulator(const Scenario& scenario,
                                       const std::array<std::vector<StepEvent>, kChannelCount>& events,
                                       double sample_time, double hover_rotor_speed)
    : events_(events),
      options_(scenario.metrics),
      ts_(sample_time),
      hover_speed_(hover_rotor_speed),
      m_(initial_metrics(scenario, events)) {
  for (int c = 0; c < kChannelCount; ++c) {
    active_[c].next_time = events[c].empty() ? std::numeric_limits<double>::infinity() : events[c][0].time;
  }
}

void MetricsAccumulator::close_event(int c) {
  StepProgress& p = progress_[c];
  close_step(events_[c], p, ts_, m_.channels[c]);
  p.active = -1;
}

void MetricsAccumulator::start_event(int c) {
  StepProgress& p = progress_[c];
  const std::vector<StepEvent>& events = events_[c];
  p = StepProgress{p.next_event + 1, p.next_event};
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

void MetricsAccumulator::add(double t, const ChannelValues& r, const ChannelValues& y, const double* rotor_speeds,
                             bool saturated) {
  const double dt = ts_;
  for (int c = 0; c < kChannelCount; ++c) {
    ChannelMetrics& ch = m_.channels[c];
    // Untracked channels are never scored or reported (x, y in attitude mode, ...).
    if (!ch.tracked) continue;
    const double e = r[c] - y[c];
    const double ae = std::abs(e);
    ch.iae += ae * dt;
    ch.ise += e * e * dt;
    ch.itae += t * ae * dt;
    ch.itse += t * e * e * dt;
    ch.max_abs_error = std::max(ch.max_abs_error, ae);

    StepProgress& p = progress_[c];
    const ActiveStep& a = active_[c];
    // A sample at or after an event's time starts it (and ends the one before).
    while (t + 1e-9 >= a.next_time) {
      close_event(c);
      start_event(c);
    }
    if (p.active < 0) continue;
    const double progress = (y[c] - a.from) * a.direction;
    p.peak_beyond = std::max(p.peak_beyond, (y[c] - a.to) * a.direction);
    if (!p.risen_low && progress >= a.rise_low) {
      p.risen_low = true;
      p.rise_low_time = t;
    }
    if (!p.risen_high && progress >= a.rise_high) {
      p.risen_high = true;
      p.rise_high_time = t;
    }
    p.inside_now = std::abs(y[c] - a.to) <= a.band;
    if (!p.inside_now) p.last_outside = t;
  }
  double effort = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double relative = (rotor_speeds[i] - hover_speed_) / hover_speed_;
    effort += relative * relative;
  }
  m_.effort += effort * dt;
  if (saturated) ++saturated_steps_;
  ++m_.steps;
  last_t_ = t;
}

void MetricsAccumulator::diverge(double t, DivergenceReason reason) {
  m_.diverged = true;
  m_.reason = reason;
  m_.divergence_time = t;
}

RolloutMetrics MetricsAccumulator::finish() {
  for (int c = 0; c < kChannelCount; ++c) {
    finish_channel(events_[c], progress_[c], ts_, m_.steps, m_.channels[c]);
    progress_[c].active = -1;
  }
  finish_totals(saturated_steps_, ts_, m_);
  return m_;
}

}  // namespace ladrc::simulation

#pragma once
// Builds RolloutMetrics online, one control period at a time, so a rollout never stores its
// trajectory. Step events are precomputed per channel; the accumulator only walks them.

#include <array>
#include <vector>

#include "simulation/rollout_metrics.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

using ChannelValues = std::array<double, kChannelCount>;

// How far one channel has come through its current step event.
struct StepProgress {
  int next_event = 0;          // index of the next event to start
  int active = -1;             // event being measured, -1 before the first
  double peak_beyond = 0.0;    // largest excursion past the new level, in the step's direction
  double last_outside = -1.0;  // last time outside the settling band
  bool inside_now = false;
  bool risen_low = false, risen_high = false;
  double rise_low_time = 0.0, rise_high_time = 0.0;
};

// The parts of the bookkeeping that the scalar accumulator and the lane form
// (simulation/batched_rollout.cpp) share, so that both end in the same numbers.
//   close_step: folds the finished step p (of events[p.active]) into ch's worst-of figures.
//   finish_channel: closes the last step, marks steps never reached as unsettled, sets the
//     RMS error over `steps` periods.
//   finish_totals: flown time and saturation fraction.
void close_step(const std::vector<StepEvent>& events, const StepProgress& p, double ts, ChannelMetrics& ch);
void finish_channel(const std::vector<StepEvent>& events, const StepProgress& p, double ts, int steps,
                    ChannelMetrics& ch);
void finish_totals(int saturated_steps, double ts, RolloutMetrics& m);
// A fresh RolloutMetrics for the scenario: tracked flags, step counts, worst-of starts.
RolloutMetrics initial_metrics(const Scenario& scenario,
                               const std::array<std::vector<StepEvent>, kChannelCount>& events);

class MetricsAccumulator {
 public:
  // `events` must outlive the accumulator (they live in the prepared scenario).
  MetricsAccumulator(const Scenario& scenario, const std::array<std::vector<StepEvent>, kChannelCount>& events,
                     double sample_time, double hover_rotor_speed);

  // Control period at time t: references r and true values y per channel, the applied
  // rotor speeds [rad/s], and whether any rotor command was clamped.
  void add(double t, const ChannelValues& r, const ChannelValues& y, const double* rotor_speeds, bool saturated);
  void diverge(double t, DivergenceReason reason);
  RolloutMetrics finish();

 private:
  void close_event(int channel);
  void start_event(int channel);

  // What add() needs of a channel's current step each period, computed when the step starts
  // (the same products add() used to form every period, hence the same numbers), and when
  // the next one starts (+inf when none is left).
  struct ActiveStep {
    double from = 0.0, to = 0.0, direction = 1.0;
    double rise_low = 0.0, rise_high = 0.0, band = 0.0;  // fractions times |step|
    double next_time = 0.0;
  };

  const std::array<std::vector<StepEvent>, kChannelCount>& events_;
  MetricOptions options_;
  double ts_;
  double hover_speed_;
  RolloutMetrics m_;
  std::array<StepProgress, kChannelCount> progress_{};
  std::array<ActiveStep, kChannelCount> active_{};
  int saturated_steps_ = 0;
  double last_t_ = 0.0;
};

}  // namespace ladrc::simulation

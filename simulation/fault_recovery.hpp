#pragma once
// How a flight recovers from a rotor fault (issue 3, item 3), read off the true position
// error as a user reads a trace: how far the aircraft strays after the fault, when it is back
// within the error band it held before the fault, and the error it settles at.
//
// The error is the Euclidean position error |r - x| of the true state [m] (x, y, z in
// position mode; z alone in attitude mode, where x and y are not controlled), one sample per
// control period.

#include <cmath>
#include <limits>
#include <vector>

#include "simulation/closed_loop.hpp"

namespace ladrc::simulation {

// Records t and |r - x| per period into storage reserved before the flight.
class PositionErrorRecorder {
 public:
  PositionErrorRecorder(int steps, bool attitude_mode) : attitude_mode_(attitude_mode) {
    times_.reserve(static_cast<std::size_t>(steps));
    errors_.reserve(static_cast<std::size_t>(steps));
  }

  template <class State>
  void record(const simulation::PeriodRecord<State>& r) {
    double sum = 0.0;
    for (const simulation::Channel c : {simulation::Channel::kX, simulation::Channel::kY, simulation::Channel::kZ}) {
      if (attitude_mode_ && c != simulation::Channel::kZ) continue;
      const int i = static_cast<int>(c);
      const double e = r.references[i] - r.state[simulation::kChannelState[i]];
      sum += e * e;
    }
    times_.push_back(r.t);
    errors_.push_back(std::sqrt(sum));
  }

  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& errors() const { return errors_; }  // [m]

 private:
  bool attitude_mode_;
  std::vector<double> times_;
  std::vector<double> errors_;
};

// Passes each period to two recorders (a trace and a position-error record, say).
template <class First, class Second>
struct RecorderPair {
  First& first;
  Second& second;
  template <class Record>
  void record(const Record& r) {
    first.record(r);
    second.record(r);
  }
};

struct FaultRecovery {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double fault_time = kNaN;  // [s]
  double window = kNaN;      // [s], length of the pre-fault band window and the steady window
  // Pre-fault error band: max |e| over [fault_time - window, fault_time) [m].
  double band = kNaN;
  double pre_fault_mean = kNaN;  // mean |e| over the same window [m]
  double peak = kNaN;            // max |e| from the fault on [m]
  double peak_after = kNaN;      // when, after the fault [s]
  // Time from the fault until |e| is within the band for good (to the end of the flight):
  // the last sample outside the band, plus one period, minus fault_time [s]; 0 if it never
  // left; NaN (recovered = false) if the flight ends outside the band or diverged.
  bool recovered = false;
  double recovery_time = kNaN;
  double steady_error = kNaN;  // mean |e| over the last `window` s of the flight [m]
  double rms_before = kNaN;    // RMS |e| over [0, fault_time) [m]
  double rms_after = kNaN;     // RMS |e| over [fault_time, end] [m]
  bool complete = false;       // the record reaches the scenario's end (no divergence)
};

// `duration`: the scenario's [s], to tell a finished flight from a diverged one; `ts`: the
// control period [s]. A record that does not cover the window before the fault yields NaN
// figures.
FaultRecovery analyse_fault_recovery(const PositionErrorRecorder& record, double fault_time, double duration, double ts,
                                     double window = 5.0);

}  // namespace ladrc::simulation

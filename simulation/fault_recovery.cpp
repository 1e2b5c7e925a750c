#include "simulation/fault_recovery.hpp"

#include <algorithm>

namespace ladrc::simulation {

FaultRecovery analyse_fault_recovery(const PositionErrorRecorder& record, double fault_time, double duration, double ts,
                                     double window) {
  FaultRecovery f;
  f.fault_time = fault_time;
  f.window = window;
  const std::vector<double>& t = record.times();
  const std::vector<double>& e = record.errors();
  const std::size_t n = t.size();
  // Sample times are k Ts; half a period of slack keeps the windows' edges off rounding.
  const double slack = 0.5 * ts;
  f.complete = n > 0 && t.back() + ts >= duration - slack;

  double band = -1.0, pre_sum = 0.0, before_sq = 0.0, after_sq = 0.0;
  int pre_count = 0, before_count = 0, after_count = 0;
  std::size_t last_outside = n;  // none yet
  for (std::size_t k = 0; k < n; ++k) {
    if (t[k] < fault_time - slack) {
      before_sq += e[k] * e[k];
      ++before_count;
      if (t[k] >= fault_time - window - slack) {
        band = std::max(band, e[k]);
        pre_sum += e[k];
        ++pre_count;
      }
    } else {
      after_sq += e[k] * e[k];
      ++after_count;
      if (!(e[k] <= f.peak)) {  // also takes the first sample (peak starts NaN)
        f.peak = e[k];
        f.peak_after = t[k] - fault_time;
      }
    }
  }
  if (pre_count > 0) {
    f.band = band;
    f.pre_fault_mean = pre_sum / pre_count;
  }
  if (before_count > 0) f.rms_before = std::sqrt(before_sq / before_count);
  if (after_count > 0) f.rms_after = std::sqrt(after_sq / after_count);
  if (pre_count > 0 && after_count > 0) {
    for (std::size_t k = 0; k < n; ++k) {
      if (t[k] >= fault_time - slack && e[k] > f.band) last_outside = k;
    }
    if (last_outside == n) {
      f.recovered = f.complete;
      f.recovery_time = f.complete ? 0.0 : FaultRecovery::kNaN;
    } else if (f.complete && last_outside + 1 < n) {
      f.recovered = true;
      f.recovery_time = t[last_outside] + ts - fault_time;
    }
  }
  if (f.complete) {
    double sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (t[k] >= duration - window - slack) {
        sum += e[k];
        ++count;
      }
    }
    if (count > 0) f.steady_error = sum / count;
  }
  return f;
}

}  // namespace ladrc::simulation

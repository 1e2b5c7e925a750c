#include "simulation/reference_signal.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace ladrc::simulation {

// The value of the last step at or before t: a binary search, since value() runs once per
// period and step_events() once per edge (a scan made 200 000 steps quadratic). On sorted
// steps it picks the step the scan did, so every result is the same to the bit.
double ReferenceSignal::level(double t) const {
  const auto after =
      std::upper_bound(steps.begin(), steps.end(), t, [](double time, const LevelStep& s) { return time < s.time; });
  return after == steps.begin() ? initial : std::prev(after)->value;
}

double ReferenceSignal::wave_value(double t) const {
  if (!has_wave || t < wave.start) return 0.0;
  const double since = t - wave.start;
  const double cycle = std::floor(since / wave.period);
  if (wave.cycles > 0 && cycle >= wave.cycles) return 0.0;
  const double phase = since - cycle * wave.period;
  return phase < wave.duty * wave.period ? wave.amplitude : 0.0;
}

double ReferenceSignal::value(double t) const {
  double r = level(t) + wave_value(t);
  if (has_sine) r += sine.amplitude * std::sin(sine.omega * t + sine.phase);
  return r;
}

std::vector<StepEvent> ReferenceSignal::step_events(double duration) const {
  std::vector<double> times;
  for (const LevelStep& s : steps) {
    if (s.time > 0.0 && s.time < duration) times.push_back(s.time);
  }
  if (has_wave && wave.period > 0.0) {
    for (int k = 0; wave.cycles == 0 || k < wave.cycles; ++k) {
      const double rise = wave.start + k * wave.period;
      if (rise >= duration) break;
      if (rise > 0.0) times.push_back(rise);
      const double fall = rise + wave.duty * wave.period;
      if (fall < duration) times.push_back(fall);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  std::vector<StepEvent> events;
  // The level just before and at each edge, without the sinusoid: a step response is
  // measured against the stepped part of the reference only.
  const double eps = 1e-9;
  for (double t : times) {
    const double before = level(t - eps) + wave_value(t - eps);
    const double after = level(t) + wave_value(t);
    if (before != after) events.push_back({t, before, after});
  }
  // A reference that starts away from the initial state is a step at t = 0; the rollout
  // adds that one, since only it knows the initial state.
  return events;
}

double ReferenceSignal::largest_step(double duration) const {
  double largest = 0.0;
  for (const StepEvent& e : step_events(duration)) largest = std::max(largest, std::abs(e.to - e.from));
  return largest;
}

double ReferenceSignal::event_count_bound(double duration) const {
  double count = static_cast<double>(steps.size());
  if (has_wave && wave.period > 0.0 && duration > wave.start) {
    double cycles = std::ceil((duration - wave.start) / wave.period);
    if (wave.cycles > 0) cycles = std::min(cycles, static_cast<double>(wave.cycles));
    count += 2.0 * cycles;
  }
  return count;
}

std::vector<std::string> ReferenceSignal::validate(const std::string& where) const {
  std::vector<std::string> errors;
  auto fail = [&](const std::string& field, double v, const char* rule) {
    std::ostringstream m;
    m << where << "/" << field << ": " << rule << ", got " << v;
    errors.push_back(m.str());
  };
  if (!std::isfinite(initial)) fail("initial", initial, "must be finite");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string at = "steps/" + std::to_string(i);
    if (!std::isfinite(steps[i].time) || steps[i].time < 0.0)
      fail(at + "/t", steps[i].time, "must be a finite time >= 0");
    if (!std::isfinite(steps[i].value)) fail(at + "/value", steps[i].value, "must be finite");
    if (i > 0 && steps[i].time < steps[i - 1].time) fail(at + "/t", steps[i].time, "steps must be in time order");
  }
  if (has_wave) {
    if (!std::isfinite(wave.start) || wave.start < 0.0)
      fail("rectangular/start", wave.start, "must be a finite time >= 0");
    if (!std::isfinite(wave.amplitude)) fail("rectangular/amplitude", wave.amplitude, "must be finite");
    if (!std::isfinite(wave.period) || wave.period <= 0.0)
      fail("rectangular/period", wave.period, "must be a positive time");
    if (!(wave.duty > 0.0 && wave.duty < 1.0)) fail("rectangular/duty", wave.duty, "must be in (0, 1)");
    if (wave.cycles < 0) fail("rectangular/cycles", wave.cycles, "must be >= 0 (0 repeats to the end)");
  }
  if (has_sine) {
    if (!std::isfinite(sine.amplitude)) fail("sine/amplitude", sine.amplitude, "must be finite");
    if (!std::isfinite(sine.omega) || sine.omega < 0.0)
      fail("sine/omega", sine.omega, "must be a finite frequency >= 0");
    if (!std::isfinite(sine.phase)) fail("sine/phase", sine.phase, "must be finite");
  }
  return errors;
}

}  // namespace ladrc::simulation

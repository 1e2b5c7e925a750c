#pragma once
// A reference for one channel: a piecewise-constant level (initial value and level steps),
// plus an optional rectangular wave and an optional sinusoid on top. Covers the paper's
// section-4 references: steps, the 3 s / 6 s / 9 s rectangular attitude waves, waypoint hold
// at (2, -2, 1) and the ellipse (4.1) as sinusoids.

#include <string>
#include <vector>

namespace ladrc::simulation {

struct LevelStep {
  double time = 0.0;   // [s]
  double value = 0.0;  // the level from `time` on [m or rad]
};

struct RectangularWave {
  double start = 0.0;      // [s], first rising edge
  double amplitude = 0.0;  // added while high
  double period = 0.0;     // [s]
  double duty = 0.5;       // fraction of the period spent high, (0, 1)
  int cycles = 0;          // 0: repeats to the end of the scenario
};

struct Sinusoid {
  double amplitude = 0.0;  // [m or rad]
  double omega = 0.0;      // [rad/s]
  double phase = 0.0;      // [rad]: amplitude sin(omega t + phase)
};

// A change of level the step-response metrics (overshoot, rise, settling) are measured on.
struct StepEvent {
  double time = 0.0;
  double from = 0.0;
  double to = 0.0;
};

class ReferenceSignal {
 public:
  double initial = 0.0;
  std::vector<LevelStep> steps;  // sorted by time (validate() checks; value() relies on it)
  bool has_wave = false;
  RectangularWave wave;
  bool has_sine = false;
  Sinusoid sine;

  double value(double t) const;
  // Level changes up to `duration`, in time order; empty for a constant or pure sinusoid.
  std::vector<StepEvent> step_events(double duration) const;
  // Largest |to - from| over the step events, 0 if none: the noise scale of DESIGN.md.
  double largest_step(double duration) const;
  // At least the number of step events up to `duration` (level steps plus two edges per
  // wave cycle), computed without listing them, so that a loader can refuse a wave of a
  // microsecond period over an hour before step_events() asks for gigabytes.
  double event_count_bound(double duration) const;
  bool is_constant() const { return steps.empty() && !has_wave && !has_sine; }

  // Errors prefixed by `where` (a JSON-pointer-like path).
  std::vector<std::string> validate(const std::string& where) const;

 private:
  double level(double t) const;
  double wave_value(double t) const;
};

}  // namespace ladrc::simulation

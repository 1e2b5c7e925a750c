#pragma once
// A flight scenario: where the aircraft starts, what it is asked to do, and what the world
// does to it (noise, disturbances, rotor faults, a plant that differs from the nominal one).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "control/fault_processor.hpp"
#include "plant/disturbance.hpp"
#include "plant/quadrotor_params.hpp"
#include "plant/rotor_faults.hpp"
#include "plant/state.hpp"
#include "simulation/reference_signal.hpp"

namespace ladrc::simulation {

// Channels that carry a reference. Position mode tracks x, y, z, psi; attitude mode (the
// paper's rectangular-wave test) tracks phi, theta, psi and holds z.
enum class Channel : int { kX = 0, kY, kZ, kPsi, kPhi, kTheta };
inline constexpr int kChannelCount = 6;
inline constexpr const char* kChannelNames[kChannelCount] = {"x", "y", "z", "psi", "phi", "theta"};
// The plant state each channel's reference applies to.
inline constexpr int kChannelState[kChannelCount] = {plant::kX,   plant::kY,   plant::kZ,
                                                     plant::kPsi, plant::kPhi, plant::kTheta};

// Additive Gaussian white noise on the measured states (never on the plant). DESIGN.md:
// sigma = level * scale, scale per signal defaulting to the reference step amplitude of
// that signal's channel, or 1 unit where that is zero or the signal has no reference.
struct NoiseSpec {
  double level = 0.0;  // 0.05 is the paper's "5 %"
  std::uint64_t seed = 1;
  // Per-signal scale in state order; values <= 0 mean "use the default".
  std::array<double, plant::kStateSize> scale{};
  // Which measured signals are noisy; all twelve by default.
  std::array<bool, plant::kStateSize> applies{true, true, true, true, true, true, true, true, true, true, true, true};

  // Whether any noise is drawn: a noise-free flight has the same measurements on every seed.
  bool enabled() const { return level > 0.0; }
};

// When a rollout is declared diverged and stopped early with a finite penalty.
struct DivergenceGuard {
  double max_tilt = 1.2;             // |phi| or |theta| beyond this [rad] (69 deg): flipped
  double ground_z = -1.0;            // z below this [m]: ground impact (start pads are z = 0)
  double max_position_error = 50.0;  // distance from the position reference [m]: runaway
  double max_speed = 50.0;           // |velocity| [m/s]: runaway
  double max_rate = 50.0;            // |angular rate| [rad/s]: spinning up
};

struct MetricOptions {
  double settling_band = 0.02;  // settling when |error| stays within band * |step|
  double rise_low = 0.1;        // rise time from this fraction of the step ...
  double rise_high = 0.9;       // ... to this one
};

// Whether the flight puts the time-delay-control fault processor (control/fault_processor.hpp,
// paper 3.3) between the cascade's commands and the mixer. A plain struct so that a tuning
// job can override it per job; off by default, which flies exactly as without the key.
struct FaultProcessorSpec {
  bool enabled = false;
  // Low-pass time constant on the deficit estimate [s], >= 0 (0: unfiltered). Default from
  // the measured trade-off of docs/fault_tolerance.md (the processor's own default).
  double filter_tau = control::FaultProcessorConfig<double>{}.filter_tau;
};

struct Scenario {
  std::string name;
  std::string description;
  double duration = 10.0;  // [s]
  plant::StateVector initial_state = plant::StateVector::Zero();
  bool attitude_mode = false;  // phi and theta references drive the angle loops directly
  std::array<ReferenceSignal, kChannelCount> references{};
  NoiseSpec noise;
  plant::Disturbances disturbances;
  plant::RotorFaultSchedule faults;
  plant::PlantVariation variation;
  DivergenceGuard guard;
  MetricOptions metrics;
  FaultProcessorSpec fault_processor;

  const ReferenceSignal& reference(Channel c) const { return references[static_cast<int>(c)]; }
  ReferenceSignal& reference(Channel c) { return references[static_cast<int>(c)]; }
  // Channels scored by the cost: x, y, z, psi in position mode; z, psi, phi, theta in
  // attitude mode.
  bool tracked(Channel c) const;

  // Every violated rule, as "field: rule, got value".
  std::vector<std::string> validate() const;
};

}  // namespace ladrc::simulation

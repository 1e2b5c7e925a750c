#pragma once
// The fault sweep of issue 3 item 5 (`simulate SCENARIO --fault-sweep`): the scenario flown
// with one rotor at a time losing 0, step, 2 step, ... up to loss_max of its thrust, with and
// without the fault processor, and the largest loss flown without divergence per rotor.
//
// Each cell replaces the scenario's fault list with the one fault {rotor, alpha = 1 - loss,
// fault_time}; everything else (noise realisation included: it is keyed by the scenario name,
// not the cell) is the scenario's, so cells differ only by the fault and the processor. The
// cells are flown in parallel (OpenMP) into slots fixed by their grid index, so the result
// does not depend on the thread count.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "simulation/fault_recovery.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc::simulation {

// Most loss levels of a sweep (each flown 8 times: 4 rotors, with and without the processor):
// a 0.0001 % step once queued 4.8 million flights, and a 1e-9 % step overflowed the count.
inline constexpr int kMaxSweepLosses = 1000;

struct FaultSweepOptions {
  double loss_step = 0.05;   // grid step of the loss, fraction in (0, 1]
  double loss_max = 0.60;    // last loss of the grid, fraction in [0, 1]
  double fault_time = 20.0;  // [s] when the rotor weakens; within the scenario's duration
  // Processor settings for the "with" cells; `enabled` is set per cell.
  simulation::FaultProcessorSpec processor{};
  int threads = 0;  // OpenMP threads; 0 = the OpenMP default
};

struct FaultSweepCell {
  int rotor = 1;      // 1..4
  double loss = 0.0;  // fraction of thrust lost, 1 - alpha
  bool processor = false;
  simulation::RolloutMetrics metrics{};
  FaultRecovery recovery{};
};

struct FaultSweepResult {
  std::vector<double> losses;         // the grid, fractions
  std::vector<FaultSweepCell> cells;  // cell(rotor, loss index, processor), see index()
  // Per rotor (0-based) and processor (0 off, 1 on): the largest grid loss such that it and
  // every smaller one flew without divergence; -1 if even the first grid loss diverged.
  std::array<std::array<double, 2>, 4> largest_flown{};

  static int index(int rotor, int loss_index, bool processor, int loss_count) {
    return ((rotor - 1) * loss_count + loss_index) * 2 + (processor ? 1 : 0);
  }
  const FaultSweepCell& cell(int rotor, int loss_index, bool processor) const {
    return cells[index(rotor, loss_index, processor, static_cast<int>(losses.size()))];
  }
};

// Flies one prepared scenario, recording the position error; must be safe to call from
// several threads at once (a const controller captured by value is).
using SweepFlight =
    std::function<simulation::RolloutMetrics(const simulation::PreparedScenario&, PositionErrorRecorder&)>;

// Every problem of the options, naming the option ("--sweep-step: ...").
std::vector<std::string> validate_fault_sweep(const FaultSweepOptions& options, const simulation::Scenario& base);

// Throws std::invalid_argument when the options are invalid or a cell cannot be prepared.
FaultSweepResult run_fault_sweep(const simulation::Scenario& base, const plant::QuadrotorParams& nominal,
                                 const SweepFlight& fly, const FaultSweepOptions& options);

}  // namespace ladrc::simulation

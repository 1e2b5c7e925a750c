#include "simulation/fault_sweep.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "parallel/parallel_for.hpp"

namespace ladrc::simulation {

std::vector<std::string> validate_fault_sweep(const FaultSweepOptions& o, const simulation::Scenario& base) {
  std::vector<std::string> errors;
  if (!(std::isfinite(o.loss_step) && o.loss_step > 0.0 && o.loss_step <= 1.0))
    errors.push_back("--sweep-step: must be a percentage in (0, 100], got " + std::to_string(100.0 * o.loss_step));
  if (!(std::isfinite(o.loss_max) && o.loss_max >= 0.0 && o.loss_max <= 1.0))
    errors.push_back("--sweep-max: must be a percentage in [0, 100], got " + std::to_string(100.0 * o.loss_max));
  if (!(std::isfinite(o.fault_time) && o.fault_time >= 0.0 && o.fault_time < base.duration))
    errors.push_back("--fault-time: must be in [0, " + std::to_string(base.duration) +
                     ") s (the scenario's duration), got " + std::to_string(o.fault_time));
  // In double: the count of a tiny step does not fit an int.
  if (const double levels = std::floor(o.loss_max / o.loss_step + 1e-9) + 1.0;
      errors.empty() && levels > kMaxSweepLosses) {
    std::ostringstream m;
    m << "--sweep-step: gives " << levels << " loss levels up to --sweep-max " << 100.0 * o.loss_max << " %; at most "
      << kMaxSweepLosses << " (a step of at least " << 100.0 * o.loss_max / (kMaxSweepLosses - 1) << " %)";
    errors.push_back(m.str());
  }
  if (o.threads < 0)
    errors.push_back("--threads: must be >= 0 (0: the OpenMP default), got " + std::to_string(o.threads));
  return errors;
}

FaultSweepResult run_fault_sweep(const simulation::Scenario& base, const plant::QuadrotorParams& nominal,
                                 const SweepFlight& fly, const FaultSweepOptions& o) {
  if (const auto errors = validate_fault_sweep(o, base); !errors.empty()) throw std::invalid_argument(errors.front());
  FaultSweepResult result;
  // Grid by index, not by accumulating the step, so that 60 % is hit exactly.
  const int count = static_cast<int>(std::floor(o.loss_max / o.loss_step + 1e-9)) + 1;
  for (int i = 0; i < count; ++i) result.losses.push_back(i * o.loss_step);
  const int cells = 4 * count * 2;
  result.cells.resize(cells);

  // Every cell is flown even when one fails; the lowest failing cell's error is reported.
  try {
    parallel::parallel_for(static_cast<std::size_t>(cells), o.threads, [&](std::size_t i) {
      FaultSweepCell& cell = result.cells[i];
      cell.processor = i % 2 == 1;
      const int loss_index = static_cast<int>(i / 2) % count;
      cell.rotor = static_cast<int>(i) / (2 * count) + 1;
      cell.loss = result.losses[static_cast<std::size_t>(loss_index)];
      simulation::Scenario s = base;
      s.faults = {};
      s.faults.add({cell.rotor, 1.0 - cell.loss, o.fault_time});
      s.fault_processor = o.processor;
      s.fault_processor.enabled = cell.processor;
      const simulation::PreparedScenario p = simulation::prepare_scenario(s, nominal);
      PositionErrorRecorder record(p.steps, s.attitude_mode);
      cell.metrics = fly(p, record);
      cell.recovery = analyse_fault_recovery(record, o.fault_time, s.duration, nominal.sample_time);
    });
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }

  for (int rotor = 1; rotor <= 4; ++rotor) {
    for (const bool processor : {false, true}) {
      double largest = -1.0;
      for (int l = 0; l < count && !result.cell(rotor, l, processor).metrics.diverged; ++l) largest = result.losses[l];
      result.largest_flown[rotor - 1][processor ? 1 : 0] = largest;
    }
  }
  return result;
}

}  // namespace ladrc::simulation

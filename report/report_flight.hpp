#pragma once
// One flight of `ladrc-tune report`: a paper scenario (optionally edited: its faults or its
// plant variation removed, to fly a healthy or nominal twin with the same noise), a
// controller (LADRC or the PID baseline), the fault processor on or off, and the full trace
// kept in memory so that figures and claims read the same numbers `simulate --trace` writes.

#include <string>
#include <utility>
#include <vector>

#include "config/gains_file.hpp"
#include "config/json_reader.hpp"
#include "config/scenario_loader.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc::report {

enum class ReportController { kLadrc, kPid };

struct FlightSpec {
  std::string id;        // unique key: "attitude_steps/ladrc_tdc"
  std::string scenario;  // paper scenario stem: "paper_attitude_steps"
  ReportController controller = ReportController::kLadrc;
  bool fault_processor = false;
  bool remove_faults = false;                // healthy twin (same name, hence the same noise)
  bool remove_plant_variation = false;       // nominal twin of mass/inertia scenarios
  const config::GainsFile* gains = nullptr;  // the set to fly (hand-picked under tuned loops)
};

struct Flight {
  FlightSpec spec;
  simulation::Scenario scenario;
  plant::QuadrotorParams plant;
  simulation::RolloutMetrics metrics;
  std::vector<std::string> columns;
  std::vector<double> values;                                    // row-major, as simulation::TraceRecorder
  std::vector<std::pair<std::string, double>> plant_parameters;  // the trace's `#` lines
  int rows = 0;

  // The column by trace name (t, psi, psi_ref, f_psi, Uc4, ...); throws std::out_of_range
  // naming it when the trace has no such column (f_* exist for LADRC only).
  std::vector<double> column(const std::string& name) const;
  bool has_column(const std::string& name) const;
};

// Where the paper scenarios come from: a directory of configs/scenarios/*.json, or the copies
// compiled into the binary when `directory` is empty; and the airframe they fly, the
// scenarios' own plant keys over it (the one the gains under test were tuned for).
class ScenarioSource {
 public:
  explicit ScenarioSource(std::string directory, plant::QuadrotorParams airframe = {})
      : directory_(std::move(directory)), airframe_(airframe) {}
  // The scenario's JSON; throws InputError naming the file when missing or malformed.
  config::Json json(const std::string& stem) const;
  std::string describe(const std::string& stem) const;  // path or "built-in configs/..."
  // Reads, parses and prepares for flight every section-4 scenario (DESIGN.md section 4) the
  // directory holds, as the flights will: InputError naming the file and field of the first
  // broken one. run_report calls it before it creates anything, so that a broken scenario
  // met half-way through the flights does not leave a half-made --out behind. The built-in
  // copies are not checked (they are the shipped files, checked by the tests).
  void check_all() const;
  // Each section-4 scenario the report flies whose plant differs from the airframe: the
  // "ladrc-tune: warning:" lines of config/airframe_mismatch.hpp, `gains` naming the set.
  std::vector<std::string> airframe_warnings(const std::string& gains) const;
  const plant::QuadrotorParams& airframe() const { return airframe_; }

 private:
  std::string directory_;
  plant::QuadrotorParams airframe_;
};

// Flies one spec; throws InputError (naming the scenario or gains) on bad input.
Flight fly_report_flight(const FlightSpec& spec, const ScenarioSource& source);

// The simulate command that flies the same flight (for the report, so a reader can check it),
// or a note when the flight is an edited twin that no shipped file describes.
std::string simulate_command_for(const FlightSpec& spec, const std::string& gains_argument);

}  // namespace ladrc::report

#include "report/report_flight.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "config/airframe_mismatch.hpp"
#include "config/embedded_config_files.hpp"
#include "config/input_error.hpp"
#include "config/scenario_loader.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/fault_recovery.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/trace_recorder.hpp"

namespace ladrc::report {

std::vector<double> Flight::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("flight " + spec.id + " has no trace column " + name);
  const std::size_t c = static_cast<std::size_t>(it - columns.begin());
  std::vector<double> out(static_cast<std::size_t>(rows));
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = values[r * columns.size() + c];
  return out;
}

bool Flight::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

config::Json ScenarioSource::json(const std::string& stem) const {
  if (!directory_.empty()) return config::read_json_file(describe(stem));
  const std::string key = "scenarios/" + stem + ".json";
  for (const auto& f : config::embedded::config_files) {
    if (f.path == key) return config::parse_json_text(std::string(f.content), describe(stem));
  }
  throw config::InputError(describe(stem) + ": not among the built-in scenarios");
}

std::string ScenarioSource::describe(const std::string& stem) const {
  if (directory_.empty()) return "built-in configs/scenarios/" + stem + ".json";
  return (std::filesystem::path(directory_) / (stem + ".json")).string();
}

namespace {

// The paper scenarios the report reads (DESIGN.md section 4).
constexpr const char* kPaperScenarios[] = {"paper_attitude_steps", "paper_hover_noise",     "paper_disturbance",
                                           "paper_mass_plus30",    "paper_inertia_minus30", "paper_rotor_fault",
                                           "paper_ellipse",        "paper_ellipse_fault"};

// The scenario file `json` of `stem` parsed into `flight` on `airframe`: InputError naming `where`.
void parse_flight_scenario(const config::Json& json, const std::string& where, const std::string& stem,
                           const plant::QuadrotorParams& airframe, Flight& flight) {
  config::LoadedScenario loaded = config::load_scenario_json(json, where, stem, airframe);
  flight.scenario = std::move(loaded.scenario);
  flight.plant = loaded.plant;
}

simulation::PreparedScenario prepare_flight(const Flight& flight, const std::string& where) {
  try {
    return simulation::prepare_scenario(flight.scenario, flight.plant);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(where + ": " + e.what());
  }
}

}  // namespace

void ScenarioSource::check_all() const {
  if (directory_.empty()) return;
  for (const char* stem : kPaperScenarios) {
    // paper_ellipse is not flown (Fig. 12 flies the faulty ellipse and its healthy twin), but
    // a broken copy in the directory given is still refused rather than silently ignored.
    if (std::string(stem) == "paper_ellipse" && !std::filesystem::exists(describe(stem))) continue;
    Flight flight;
    parse_flight_scenario(json(stem), describe(stem), stem, airframe_, flight);
    (void)prepare_flight(flight, describe(stem));
  }
}

std::vector<std::string> ScenarioSource::airframe_warnings(const std::string& gains) const {
  std::vector<std::string> out;
  for (const char* stem : kPaperScenarios) {
    // paper_ellipse is not flown (see check_all).
    if (std::string(stem) == "paper_ellipse") continue;
    Flight flight;
    parse_flight_scenario(json(stem), describe(stem), stem, airframe_, flight);
    for (std::string& w : config::airframe_mismatch_warnings(airframe_, flight.plant, flight.scenario.name, gains))
      out.push_back(std::move(w));
  }
  return out;
}

Flight fly_report_flight(const FlightSpec& spec, const ScenarioSource& source) {
  if (spec.gains == nullptr) throw std::logic_error("fly_report_flight: no gains for " + spec.id);
  config::Json json = source.json(spec.scenario);
  // Edits at the JSON level, before parsing, so the twin is exactly the file minus a key;
  // the name stays, so the noise realisation (keyed by name and seed) is the same.
  if (json.is_object()) {
    if (spec.remove_faults) json.erase("faults");
    if (spec.remove_plant_variation) json.erase("plant_variation");
  }
  const std::string where = source.describe(spec.scenario);
  Flight flight;
  flight.spec = spec;
  parse_flight_scenario(json, where, spec.scenario, source.airframe(), flight);
  flight.scenario.fault_processor.enabled = spec.fault_processor;
  const simulation::PreparedScenario prepared = prepare_flight(flight, where);
  const bool ladrc = spec.controller == ReportController::kLadrc;
  simulation::TraceRecorder trace(prepared, prepared.steps, ladrc);
  try {
    if (ladrc) {
      const auto cascade = objectives::make_ladrc_cascade(flight.plant, spec.gains->ladrc);
      flight.metrics = simulation::fly(prepared, cascade, trace);
    } else {
      const auto cascade = objectives::make_pid_cascade(flight.plant, spec.gains->pid);
      flight.metrics = simulation::fly(prepared, cascade, trace);
    }
  } catch (const std::invalid_argument& e) {
    throw config::InputError(spec.gains->source + ": " + e.what());
  }
  flight.columns = trace.columns();
  flight.values = trace.values();
  flight.plant_parameters = trace.plant_parameters();
  flight.rows = trace.rows();
  return flight;
}

std::string simulate_command_for(const FlightSpec& spec, const std::string& gains_argument) {
  std::string command = "ladrc-tune simulate configs/scenarios/" + spec.scenario + ".json --gains " + gains_argument +
                        " --controller " + (spec.controller == ReportController::kLadrc ? "ladrc" : "pid") +
                        " --fault-processor " + (spec.fault_processor ? "on" : "off");
  if (spec.remove_faults) command += "   (with the file's \"faults\" removed)";
  if (spec.remove_plant_variation) command += "   (with the file's \"plant_variation\" removed)";
  return command;
}

}  // namespace ladrc::report

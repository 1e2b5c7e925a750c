// `ladrc-tune simulate SCENARIO.json`: fly one scenario with a gain set and report how it
// went; optionally write the per-period trace and the metrics. `--fault-processor` switches
// the time-delay-control fault processor (control/fault_processor.hpp) on or off over the
// scenario's own setting; `--fault-sweep` flies the rotor-loss grid of simulation/fault_sweep.hpp
// instead of the single flight. The flight is on the airframe the gains were tuned for
// (gains.json "airframe"), the scenario's own plant keys over it; stderr says when the two
// differ. `simulate --job JOB.json [--stage NAME]` instead prints each stage's cost of the
// gains on the job's flights, as metrics.json's "cost_final" (tuning/stage_cost.hpp).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/thread_option.hpp"
#include "config/airframe_mismatch.hpp"
#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/job_loader.hpp"
#include "config/plant_keys.hpp"
#include "config/scenario_loader.hpp"
#include "control/enum_names.hpp"
#include "control/ladrc_gains.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "output/atomic_file.hpp"
#include "output/metrics_json.hpp"
#include "output/output_path.hpp"
#include "output/trace_csv.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/fault_recovery.hpp"
#include "simulation/fault_sweep.hpp"
#include "simulation/trace_recorder.hpp"
#include "tuning/stage_cost.hpp"

namespace ladrc::app {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string gains;
  std::string job;    // --job: score the job's stages instead of flying one scenario
  std::string stage;  // --stage: that stage only
  std::string controller = "ladrc";
  std::string eso = "zoh";
  std::string trace;
  std::string metrics;
  bool quiet = false;
  std::string fault_processor = "scenario";  // on, off, or the scenario's fault_processor
  double filter_tau = 0.0;                   // used only when --filter-tau is given
  bool fault_sweep = false;
  double sweep_step_percent = 5.0;
  double sweep_max_percent = 60.0;
  double fault_time = -1.0;  // < 0: the scenario's first fault, else 20 s
  long long threads = 0;
  std::string sweep_json;
  std::vector<std::string> given_flags;  // those of kSingleFlightFlags given

  bool given(const std::string& flag) const {
    return std::find(given_flags.begin(), given_flags.end(), flag) != given_flags.end();
  }
};

// An output written to stdout ("-") has stdout to itself: the summary is left out, as with
// --quiet, so that what is piped on is the file alone.
bool prints_summary(const SimulateOptions& o) {
  return !o.quiet && o.trace != output::kStandardOutputPath && o.metrics != output::kStandardOutputPath &&
         o.sweep_json != output::kStandardOutputPath;
}

// The fault processor the flight uses: the scenario's, overridden by the command line.
simulation::FaultProcessorSpec processor_spec(const SimulateOptions& o, const simulation::Scenario& s) {
  simulation::FaultProcessorSpec spec = s.fault_processor;
  if (o.fault_processor == "on")
    spec.enabled = true;
  else if (o.fault_processor == "off")
    spec.enabled = false;
  if (o.given("--filter-tau")) spec.filter_tau = o.filter_tau;
  return spec;
}

std::string processor_label(const simulation::FaultProcessorSpec& spec) {
  if (!spec.enabled) return "off";
  std::ostringstream s;
  s << "on (filter_tau " << spec.filter_tau << " s)";
  return s.str();
}

// The first fault's start, where the recovery is measured from; NaN without faults.
double first_fault_time(const simulation::Scenario& s) {
  double t = std::nan("");
  for (int i = 0; i < s.faults.size(); ++i) {
    if (s.faults[i].alpha != 1.0 && !(s.faults[i].start >= t)) t = s.faults[i].start;
  }
  return t;
}

config::Json recovery_to_json(const simulation::FaultRecovery& f) {
  const auto num = [](double v) { return std::isfinite(v) ? config::Json(v) : config::Json(nullptr); };
  return config::Json{{"fault_time", num(f.fault_time)},
                      {"window", num(f.window)},
                      {"band", num(f.band)},
                      {"pre_fault_mean", num(f.pre_fault_mean)},
                      {"peak", num(f.peak)},
                      {"peak_after", num(f.peak_after)},
                      {"recovered", f.recovered},
                      {"recovery_time", num(f.recovery_time)},
                      {"steady_error", num(f.steady_error)},
                      {"rms_before", num(f.rms_before)},
                      {"rms_after", num(f.rms_after)}};
}

std::string format_cell(double v, int precision = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

void print_summary(std::ostream& out, const simulation::Scenario& s, const simulation::RolloutMetrics& m,
                   const std::string& controller, const std::string& gains_source, double cost) {
  out << "scenario " << s.name << " (" << s.duration << " s) with " << controller << " gains from " << gains_source
      << "\n";
  if (m.diverged) {
    out << "DIVERGED at t = " << m.divergence_time << " s: " << simulation::divergence_reason_name(m.reason) << "\n";
  } else {
    out << "flew the whole scenario without diverging\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-7s %10s %10s %10s %11s %9s %11s\n", "channel", "IAE", "ITAE", "max|e|",
                "overshoot%", "rise[s]", "settle[s]");
  out << line;
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked) continue;
    const bool steps = ch.step_count > 0;
    std::snprintf(line, sizeof line, "%-7s %10s %10s %10s %11s %9s %11s\n", simulation::kChannelNames[c],
                  format_cell(ch.iae).c_str(), format_cell(ch.itae).c_str(), format_cell(ch.max_abs_error).c_str(),
                  steps ? format_cell(ch.overshoot_percent).c_str() : "-",
                  steps ? format_cell(ch.rise_time).c_str() : "-",
                  steps ? (ch.settled ? format_cell(ch.settling_time).c_str() : "unsettled") : "-");
    out << line;
  }
  out << "effort " << format_cell(m.effort) << " s, rotor saturation " << format_cell(100.0 * m.saturation_fraction, 3)
      << " % of periods, cost (ITAE, default weights) " << format_cell(cost, 6) << "\n";
  out << "rotor speed change per period: RMS " << format_cell(m.rotor_rate_rms) << " rad/s, max "
      << format_cell(m.max_rotor_step) << " rad/s; RMS by command axis:";
  for (int k = 0; k < 4; ++k)
    out << " " << simulation::kCommandAxisNames[k].name << " " << format_cell(m.rotor_rate_rms_by_axis[k]);
  out << " rad/s\n";
  out << "attitude: max |phi| " << format_cell(m.max_abs_phi) << " rad, max |theta| " << format_cell(m.max_abs_theta)
      << " rad, beyond the tilt limit " << format_cell(m.tilt_limit) << " rad for " << format_cell(m.tilt_excess)
      << " rad s\n";
}

void print_recovery(std::ostream& out, const simulation::FaultRecovery& f) {
  out << "fault at " << format_cell(f.fault_time) << " s, position error |r - x| of the true state:\n"
      << "  pre-fault band (max over the " << format_cell(f.window) << " s before) " << format_cell(f.band)
      << " m, mean " << format_cell(f.pre_fault_mean) << " m\n"
      << "  peak after the fault " << format_cell(f.peak) << " m, " << format_cell(f.peak_after) << " s after it\n"
      << "  back within the band for good "
      << (f.recovered ? format_cell(f.recovery_time) + " s after the fault" : std::string("never (by the end)")) << "\n"
      << "  steady error (mean over the last " << format_cell(f.window) << " s) " << format_cell(f.steady_error)
      << " m; RMS before / after the fault " << format_cell(f.rms_before) << " / " << format_cell(f.rms_after)
      << " m\n";
}

std::string percent(double fraction) {
  return fraction < 0.0 ? std::string("none") : format_cell(100.0 * fraction, 4) + " %";
}

void print_sweep(std::ostream& out, const simulation::Scenario& s, const simulation::FaultSweepResult& r,
                 const simulation::FaultSweepOptions& o, const std::string& controller,
                 const std::string& gains_source) {
  out << "fault sweep of " << s.name << " with " << controller << " gains from " << gains_source
      << ": one rotor at a time "
      << "loses 0.." << format_cell(100.0 * r.losses.back()) << " % in " << format_cell(100.0 * o.loss_step)
      << " % steps at t = " << format_cell(o.fault_time) << " s; processor filter_tau "
      << format_cell(o.processor.filter_tau) << " s\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-6s %-22s %-22s %s\n", "rotor", "largest loss flown", "",
                "grid (. flew, x diverged)");
  out << line;
  std::snprintf(line, sizeof line, "%-6s %-22s %-22s\n", "", "without processor", "with processor");
  out << line;
  for (int rotor = 1; rotor <= 4; ++rotor) {
    std::string grid[2];
    for (int p = 0; p < 2; ++p) {
      for (std::size_t l = 0; l < r.losses.size(); ++l)
        grid[p] += r.cell(rotor, int(l), p == 1).metrics.diverged ? 'x' : '.';
    }
    std::snprintf(line, sizeof line, "%-6d %-22s %-22s without %s  with %s\n", rotor,
                  percent(r.largest_flown[rotor - 1][0]).c_str(), percent(r.largest_flown[rotor - 1][1]).c_str(),
                  grid[0].c_str(), grid[1].c_str());
    out << line;
  }
  out << "peak position error after the fault [m] (without / with processor; x: diverged):\n";
  std::snprintf(line, sizeof line, "%-7s", "loss %");
  out << line;
  for (int rotor = 1; rotor <= 4; ++rotor) {
    std::snprintf(line, sizeof line, " %19s", ("rotor " + std::to_string(rotor)).c_str());
    out << line;
  }
  out << "\n";
  for (std::size_t l = 0; l < r.losses.size(); ++l) {
    std::snprintf(line, sizeof line, "%-7s", format_cell(100.0 * r.losses[l]).c_str());
    out << line;
    for (int rotor = 1; rotor <= 4; ++rotor) {
      std::string pair;
      for (int p = 0; p < 2; ++p) {
        const simulation::FaultSweepCell& c = r.cell(rotor, int(l), p == 1);
        pair += (p ? " / " : "") + (c.metrics.diverged ? std::string("x") : format_cell(c.recovery.peak, 3));
      }
      std::snprintf(line, sizeof line, " %19s", pair.c_str());
      out << line;
    }
    out << "\n";
  }
}

config::Json sweep_to_json(const simulation::Scenario& s, const simulation::FaultSweepResult& r,
                           const simulation::FaultSweepOptions& o, const std::string& controller,
                           const std::string& gains_source) {
  config::Json cells = config::Json::array();
  for (const simulation::FaultSweepCell& c : r.cells) {
    cells.push_back(
        {{"rotor", c.rotor},
         {"loss", c.loss},
         {"fault_processor", c.processor},
         {"diverged", c.metrics.diverged},
         {"divergence_time",
          std::isfinite(c.metrics.divergence_time) ? config::Json(c.metrics.divergence_time) : config::Json(nullptr)},
         {"divergence_reason", simulation::divergence_reason_name(c.metrics.reason)},
         {"saturation_fraction", c.metrics.saturation_fraction},
         {"recovery", recovery_to_json(c.recovery)}});
  }
  config::Json largest = config::Json::array();
  for (int rotor = 1; rotor <= 4; ++rotor) {
    const auto value = [&](int p) {
      return r.largest_flown[rotor - 1][p] < 0 ? config::Json(nullptr) : config::Json(r.largest_flown[rotor - 1][p]);
    };
    largest.push_back({{"rotor", rotor}, {"without_processor", value(0)}, {"with_processor", value(1)}});
  }
  return config::Json{{"scenario", s.name},
                      {"controller", controller},
                      {"gains_source", gains_source},
                      {"fault_time", o.fault_time},
                      {"loss_step", o.loss_step},
                      {"losses", r.losses},
                      {"filter_tau", o.processor.filter_tau},
                      {"largest_loss_flown", largest},
                      {"cells", cells}};
}

int run_sweep(const SimulateOptions& o, const config::LoadedScenario& loaded, const config::GainsFile& gains,
              control::EsoDiscretisation discretisation) {
  simulation::FaultSweepOptions so;
  so.loss_step = o.sweep_step_percent / 100.0;
  so.loss_max = o.sweep_max_percent / 100.0;
  const double scenario_fault = first_fault_time(loaded.scenario);
  so.fault_time = o.fault_time >= 0.0 ? o.fault_time : std::isfinite(scenario_fault) ? scenario_fault : 20.0;
  so.processor = loaded.scenario.fault_processor;
  check_threads(o.threads);
  so.threads = static_cast<int>(o.threads);
  if (o.fault_time < 0.0 && o.given("--fault-time"))
    throw config::InputError("--fault-time: must be a time >= 0 s, got " + format_cell(o.fault_time));
  if (const auto problems = simulation::validate_fault_sweep(so, loaded.scenario); !problems.empty()) {
    std::string message = problems.front();
    for (std::size_t i = 1; i < problems.size(); ++i) message += "; " + problems[i];
    throw config::InputError(message);
  }
  simulation::FaultSweepResult result;
  try {
    simulation::SweepFlight flight;
    if (o.controller == "ladrc") {
      const auto cascade = objectives::make_ladrc_cascade(loaded.plant, gains.ladrc, discretisation);
      flight = [cascade](const simulation::PreparedScenario& p, simulation::PositionErrorRecorder& r) {
        return simulation::fly(p, cascade, r);
      };
    } else {
      const auto cascade = objectives::make_pid_cascade(loaded.plant, gains.pid);
      flight = [cascade](const simulation::PreparedScenario& p, simulation::PositionErrorRecorder& r) {
        return simulation::fly(p, cascade, r);
      };
    }
    result = simulation::run_fault_sweep(loaded.scenario, loaded.plant, flight, so);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(o.scenario + ": " + e.what());
  }
  if (!o.sweep_json.empty()) {
    output::write_file_atomically(
        o.sweep_json, sweep_to_json(loaded.scenario, result, so, o.controller, gains.source).dump(2) + "\n");
  }
  if (prints_summary(o)) print_sweep(std::cout, loaded.scenario, result, so, o.controller, gains.source);
  return config::kExitSuccess;
}

// Flags that shape one scenario's flight, which a job's stages set themselves.
constexpr const char* kSingleFlightFlags[] = {"--controller",      "--eso",        "--trace",       "--metrics",
                                              "--fault-processor", "--filter-tau", "--fault-sweep", "--sweep-step",
                                              "--sweep-max",       "--fault-time", "--threads",     "--sweep-json"};

// `simulate --job`: each stage's cost of the gains on the job's airframe and flights.
int run_job_costs(const SimulateOptions& o) {
  if (!o.scenario.empty())
    throw config::InputError("scenario " + o.scenario + ": not with --job (it flies the job's stage scenarios)");
  for (const char* flag : kSingleFlightFlags) {
    if (o.given(flag)) throw config::InputError(std::string(flag) + ": not with --job (the job sets its flights)");
  }
  const config::Job job = config::load_job(o.job);
  std::vector<std::size_t> stages;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    if (o.stage.empty() || job.stages[i].name == o.stage) stages.push_back(i);
  }
  if (stages.empty()) {
    std::vector<std::string> names;
    std::string listed;
    for (const config::StageSpec& s : job.stages) {
      names.push_back(s.name);
      listed += " " + s.name;
    }
    std::string message = "--stage " + o.stage + ": " + o.job + " has no such stage";
    if (auto s = config::did_you_mean(o.stage, names)) message += " (did you mean \"" + *s + "\"?)";
    throw config::InputError(message + "; its stages:" + listed);
  }
  // Loops the gains file lacks keep the job's initial gains, which --gains defaults to.
  objectives::LadrcGainSet gains = job.initial_gains;
  std::string gains_source = "the job's initial gains (" + job.initial_gains_source + ")";
  if (!o.gains.empty()) {
    const config::GainsFile file = config::load_gains_file(o.gains);
    for (int i = 0; i < control::kLoopCount; ++i) {
      if (file.has_ladrc[i]) gains[i] = file.ladrc[i];
    }
    gains_source = o.gains;
    if (file.airframe) {
      const std::vector<std::string> keys = config::differing_plant_keys(*file.airframe, job.plant);
      if (!keys.empty())
        std::cerr << "ladrc-tune: warning: the gains (" << o.gains
                  << ") were tuned for another airframe than the job's ("
                  << config::describe_plant_changes(*file.airframe, job.plant, keys) << "); flying the job's\n";
    }
  }
  std::vector<double> costs;
  for (std::size_t i : stages) costs.push_back(tuning::stage_cost(job, job.stages[i], gains, 1));
  if (!o.quiet) {
    std::cout << "job " << job.name << " (" << o.job << ") with LADRC gains from " << gains_source
              << ": each stage's cost on its training flights (metrics.json \"cost_final\" for the gains tune wrote)\n";
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const config::StageSpec& stage = job.stages[stages[k]];
      std::cout << "stage " << stage.name << ": cost " << config::shortest(costs[k]) << " ("
                << objectives::criterion_name(stage.cost.criterion) << ", "
                << objectives::aggregate_name(stage.ensemble.aggregate) << " over " << stage.scenarios.size()
                << " flight(s))\n";
    }
  }
  return config::kExitSuccess;
}

int run_simulate(const SimulateOptions& o) {
  if (!o.stage.empty() && o.job.empty()) throw config::InputError("--stage: only with --job JOB.json");
  if (!o.job.empty()) return run_job_costs(o);
  if (o.scenario.empty()) throw config::InputError("scenario: a scenario file is required (or --job JOB.json)");
  if (o.controller != "ladrc" && o.controller != "pid")
    throw config::InputError("--controller: must be ladrc or pid, got \"" + o.controller + "\"");
  const std::optional<control::EsoDiscretisation> discretisation =
      control::from_name(control::kEsoDiscretisationNames, o.eso);
  if (!discretisation) {
    std::string accepted;  // "zoh or euler", from the table the job files are read with
    for (const auto& entry : control::kEsoDiscretisationNames)
      accepted += (accepted.empty() ? "" : " or ") + std::string(entry.name);
    throw config::InputError("--eso: must be " + accepted + ", got \"" + o.eso + "\"");
  }
  if (o.fault_processor != "on" && o.fault_processor != "off" && o.fault_processor != "scenario")
    throw config::InputError("--fault-processor: must be on, off or scenario, got \"" + o.fault_processor + "\"");
  if (o.given("--filter-tau") && !(std::isfinite(o.filter_tau) && o.filter_tau >= 0.0 && o.filter_tau <= 10.0))
    throw config::InputError("--filter-tau: must be a time in [0, 10] s (0: unfiltered), got " +
                             format_cell(o.filter_tau));
  if (o.fault_sweep && !o.trace.empty())
    throw config::InputError("--trace: not available with --fault-sweep (many flights)");
  if (!o.fault_sweep) {
    for (const char* flag : {"--sweep-step", "--sweep-max", "--fault-time", "--sweep-json", "--threads"}) {
      if (o.given(flag)) throw config::InputError(std::string(flag) + ": only with --fault-sweep");
    }
  }
  const std::vector<std::pair<std::string, std::string>> outputs = {
      {"--trace", o.trace}, {"--metrics", o.metrics}, {"--sweep-json", o.sweep_json}};
  for (const auto& [flag, path] : outputs) {
    if (path.empty()) continue;
    output::check_output_path(path, flag);
    output::refuse_input_as_output(path, flag, {o.scenario, o.gains});
  }
  output::refuse_shared_outputs(outputs);

  const config::GainsFile gains = o.gains.empty()
                                      ? config::hand_picked_gains()
                                      : config::overlay(config::hand_picked_gains(), config::load_gains_file(o.gains));
  // The airframe the gains were tuned for, the scenario's own plant keys over it.
  const plant::QuadrotorParams airframe = gains.airframe.value_or(plant::QuadrotorParams{});
  config::LoadedScenario loaded = config::load_scenario(o.scenario, airframe);
  loaded.scenario.fault_processor = processor_spec(o, loaded.scenario);
  if (gains.airframe) {
    for (const std::string& w :
         config::airframe_mismatch_warnings(airframe, loaded.plant, loaded.scenario.name, gains.source))
      std::cerr << w << "\n";
  }
  if (o.fault_sweep) return run_sweep(o, loaded, gains, *discretisation);

  const simulation::PreparedScenario prepared = [&] {
    try {
      return simulation::prepare_scenario(loaded.scenario, loaded.plant);
    } catch (const std::invalid_argument& e) {
      throw config::InputError(o.scenario + ": " + e.what());
    }
  }();

  const bool want_trace = !o.trace.empty();
  simulation::TraceRecorder trace(prepared, want_trace ? prepared.steps : 0, o.controller == "ladrc");
  simulation::PositionErrorRecorder errors(prepared.steps, loaded.scenario.attitude_mode);
  simulation::RecorderPair<simulation::TraceRecorder, simulation::PositionErrorRecorder> both{trace, errors};
  simulation::RolloutMetrics metrics;
  try {
    if (o.controller == "ladrc") {
      const auto cascade = objectives::make_ladrc_cascade(loaded.plant, gains.ladrc, *discretisation);
      metrics = want_trace ? simulation::fly(prepared, cascade, both) : simulation::fly(prepared, cascade, errors);
    } else {
      const auto cascade = objectives::make_pid_cascade(loaded.plant, gains.pid);
      metrics = want_trace ? simulation::fly(prepared, cascade, both) : simulation::fly(prepared, cascade, errors);
    }
  } catch (const std::invalid_argument& e) {
    throw config::InputError(gains.source + ": " + e.what());
  }
  const double cost = objectives::rollout_cost(objectives::CostSpec{}, metrics);
  const double fault_time = first_fault_time(loaded.scenario);
  const bool has_fault = std::isfinite(fault_time);
  const simulation::FaultRecovery recovery =
      has_fault
          ? simulation::analyse_fault_recovery(errors, fault_time, loaded.scenario.duration, loaded.plant.sample_time)
          : simulation::FaultRecovery{};

  // The result is computed; write it before anything can fail on the console.
  if (want_trace) output::write_file_atomically(o.trace, output::format_trace_csv(trace));
  if (!o.metrics.empty()) {
    config::Json j = output::metrics_to_json(metrics, loaded.scenario, cost);
    j["controller"] = o.controller;
    j["eso"] = o.eso;
    j["gains_source"] = gains.source;
    j["fault_processor"] = {{"enabled", loaded.scenario.fault_processor.enabled},
                            {"filter_tau", loaded.scenario.fault_processor.filter_tau}};
    if (has_fault) j["fault_recovery"] = recovery_to_json(recovery);
    output::write_file_atomically(o.metrics, j.dump(2) + "\n");
  }
  if (prints_summary(o)) {
    print_summary(std::cout, loaded.scenario, metrics, o.controller, gains.source, cost);
    std::cout << "fault processor " << processor_label(loaded.scenario.fault_processor) << "\n";
    if (has_fault) print_recovery(std::cout, recovery);
  }
  return config::kExitSuccess;
}

}  // namespace

void add_simulate_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sub = root.add_subcommand(
      "simulate", "Fly one scenario with a gain set and report its metrics, or (--job) print a job's stage costs");
  sub->add_option("scenario", options->scenario, "Scenario file (configs/scenarios/*.json); not with --job");
  sub->add_option("--gains", options->gains,
                  "Gains file (format ladrc-gains); loops it lacks keep the built-in hand-picked gains (with --job: "
                  "the job's initial gains). The flight is on the file's \"airframe\", the scenario's plant keys "
                  "over it");
  sub->add_option("--job", options->job,
                  "Tuning job: print each stage's cost of the gains on the job's airframe and flights, with its "
                  "cost, ensemble and weights (metrics.json \"cost_final\")");
  sub->add_option("--stage", options->stage, "With --job: that stage only (default: every stage, a line each)");
  sub->add_option("--controller", options->controller, "ladrc (default) or pid (the paper's baseline)");
  sub->add_option("--eso", options->eso, "LADRC observer discretisation: zoh (default) or euler");
  sub->add_option("--trace", options->trace, "Write the per-period trace CSV here");
  sub->add_option("--metrics", options->metrics, "Write the metrics JSON here");
  sub->add_flag("--quiet", options->quiet, "Print nothing on success");
  sub->add_option("--fault-processor", options->fault_processor,
                  "Time-delay-control fault processor: on, off, or scenario (default: the scenario's "
                  "\"fault_processor\" key; off without it)");
  // The fallback named from the processor's own default, so that the help cannot drift from it.
  std::ostringstream filter_tau_help;
  filter_tau_help << "Fault processor low-pass time constant [s] (default: the scenario's, else "
                  << simulation::FaultProcessorSpec{}.filter_tau << "; 0: unfiltered)";
  sub->add_option("--filter-tau", options->filter_tau, filter_tau_help.str());
  sub->add_flag("--fault-sweep", options->fault_sweep,
                "Fly the scenario with one rotor at a time losing 0..--sweep-max % of thrust, with and without "
                "the fault processor, and report the largest loss flown without divergence");
  sub->add_option("--sweep-step", options->sweep_step_percent, "Fault sweep loss step [%] (default 5)");
  sub->add_option("--sweep-max", options->sweep_max_percent, "Fault sweep largest loss [%] (default 60)");
  sub->add_option("--fault-time", options->fault_time,
                  "Fault sweep: when the rotor weakens [s] (default: the scenario's first fault, else 20)");
  sub->add_option("--threads", options->threads, "Fault sweep: OpenMP threads (default 0 = all cores)");
  sub->add_option("--sweep-json", options->sweep_json, "Fault sweep: write every cell's result as JSON here");
  sub->callback([options, sub, &exit_code] {
    options->given_flags.clear();
    for (const char* flag : kSingleFlightFlags) {
      if (sub->count(flag) > 0) options->given_flags.emplace_back(flag);
    }
    exit_code = run_simulate(*options);
  });
}

}  // namespace ladrc::app

// `ladrc-tune simulate SCENARIO.json`: fly one scenario with a gain set and report how it
// went; optionally write the per-period trace and the metrics.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/atomic_file.hpp"
#include "app/commands.hpp"
#include "app/gains_file.hpp"
#include "app/input_error.hpp"
#include "app/metrics_json.hpp"
#include "app/scenario_loader.hpp"
#include "app/trace_csv.hpp"
#include "objectives/closed_loop.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "objectives/trace_recorder.hpp"

namespace ladrc::app {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string gains;
  std::string controller = "ladrc";
  std::string eso = "zoh";
  std::string trace;
  std::string metrics;
  bool quiet = false;
};

std::string format_cell(double v, int precision = 4) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

void print_summary(std::ostream& out, const objectives::Scenario& s, const objectives::RolloutMetrics& m,
                   const std::string& controller, const std::string& gains_source, double cost) {
  out << "scenario " << s.name << " (" << s.duration << " s) with " << controller << " gains from " << gains_source << "\n";
  if (m.diverged) {
    out << "DIVERGED at t = " << m.divergence_time << " s: " << objectives::divergence_reason_name(m.reason) << "\n";
  } else {
    out << "flew the whole scenario without diverging\n";
  }
  char line[256];
  std::snprintf(line, sizeof line, "%-7s %10s %10s %10s %11s %9s %11s\n", "channel", "IAE", "ITAE", "max|e|",
                "overshoot%", "rise[s]", "settle[s]");
  out << line;
  for (int c = 0; c < objectives::kChannelCount; ++c) {
    const objectives::ChannelMetrics& ch = m.channels[c];
    if (!ch.tracked) continue;
    const bool steps = ch.step_count > 0;
    std::snprintf(line, sizeof line, "%-7s %10s %10s %10s %11s %9s %11s\n", objectives::kChannelNames[c],
                  format_cell(ch.iae).c_str(), format_cell(ch.itae).c_str(), format_cell(ch.max_abs_error).c_str(),
                  steps ? format_cell(ch.overshoot_percent).c_str() : "-", steps ? format_cell(ch.rise_time).c_str() : "-",
                  steps ? (ch.settled ? format_cell(ch.settling_time).c_str() : "unsettled") : "-");
    out << line;
  }
  out << "effort " << format_cell(m.effort) << " s, rotor saturation " << format_cell(100.0 * m.saturation_fraction, 3)
      << " % of periods, cost (ITAE, default weights) " << format_cell(cost, 6) << "\n";
}

int run_simulate(const SimulateOptions& o) {
  if (o.controller != "ladrc" && o.controller != "pid")
    throw InputError("--controller: must be ladrc or pid, got \"" + o.controller + "\"");
  if (o.eso != "zoh" && o.eso != "euler") throw InputError("--eso: must be zoh or euler, got \"" + o.eso + "\"");
  for (const std::string* path : {&o.trace, &o.metrics}) {
    if (path->empty()) continue;
    const std::filesystem::path parent = std::filesystem::path(*path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
      throw InputError(*path + ": directory " + parent.string() + " does not exist");
  }

  const LoadedScenario loaded = load_scenario(o.scenario);
  const GainsFile gains = o.gains.empty() ? hand_picked_gains() : overlay(hand_picked_gains(), load_gains_file(o.gains));

  const objectives::PreparedScenario prepared = [&] {
    try {
      return objectives::prepare_scenario(loaded.scenario, loaded.plant);
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scenario + ": " + e.what());
    }
  }();

  const bool want_trace = !o.trace.empty();
  objectives::TraceRecorder trace(want_trace ? prepared.steps : 0, o.controller == "ladrc");
  objectives::RolloutMetrics metrics;
  try {
    if (o.controller == "ladrc") {
      const auto discretisation =
          o.eso == "euler" ? control::EsoDiscretisation::kEuler : control::EsoDiscretisation::kZeroOrderHold;
      const auto cascade = objectives::make_ladrc_cascade(loaded.plant, gains.ladrc, discretisation);
      metrics = want_trace ? objectives::fly(prepared, cascade, trace) : objectives::fly(prepared, cascade);
    } else {
      const auto cascade = objectives::make_pid_cascade(loaded.plant, gains.pid);
      metrics = want_trace ? objectives::fly(prepared, cascade, trace) : objectives::fly(prepared, cascade);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(gains.source + ": " + e.what());
  }
  const double cost = objectives::rollout_cost(objectives::CostSpec{}, metrics);

  // The result is computed; write it before anything can fail on the console.
  if (want_trace) write_file_atomically(o.trace, format_trace_csv(trace));
  if (!o.metrics.empty()) {
    Json j = metrics_to_json(metrics, loaded.scenario, cost);
    j["controller"] = o.controller;
    j["eso"] = o.eso;
    j["gains_source"] = gains.source;
    write_file_atomically(o.metrics, j.dump(2) + "\n");
  }
  if (!o.quiet) print_summary(std::cout, loaded.scenario, metrics, o.controller, gains.source, cost);
  return kExitSuccess;
}

}  // namespace

void add_simulate_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sub = root.add_subcommand("simulate", "Fly one scenario with a gain set and report its metrics");
  sub->add_option("scenario", options->scenario, "Scenario file (configs/scenarios/*.json)")->required();
  sub->add_option("--gains", options->gains,
                  "Gains file (format ladrc-gains); loops it lacks keep the built-in hand-picked gains");
  sub->add_option("--controller", options->controller, "ladrc (default) or pid (the paper's baseline)");
  sub->add_option("--eso", options->eso, "LADRC observer discretisation: zoh (default) or euler");
  sub->add_option("--trace", options->trace, "Write the per-period trace CSV here");
  sub->add_option("--metrics", options->metrics, "Write the metrics JSON here");
  sub->add_flag("--quiet", options->quiet, "Print nothing on success");
  sub->callback([options, &exit_code] { exit_code = run_simulate(*options); });
}

}  // namespace ladrc::app

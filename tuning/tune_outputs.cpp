#include "tuning/tune_outputs.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "config/input_error.hpp"
#include "config/plant_keys.hpp"
#include "objectives/cost.hpp"
#include "objectives/loop_margins.hpp"
#include "optimizer/enums.hpp"
#include "output/file_set.hpp"
#include "output/metrics_json.hpp"
#include "output/number_format.hpp"
#include "output/output_directory.hpp"
#include "output/output_path.hpp"
#include "output/version.hpp"
#include "tuning/box_walls.hpp"

namespace ladrc::tuning {
namespace {

std::string number(double v) {
  std::string s;
  output::append_number(s, v);
  return s;
}

// Text from a job that lands in a generated comment: printable ASCII only, no comment
// terminators, so a job name can never close the comment or the line.
std::string comment_safe(const std::string& text) {
  std::string out;
  for (char c : text) out += (c >= 32 && c < 127 && c != '\\') ? c : '?';
  std::size_t at;
  while ((at = out.find("*/")) != std::string::npos) out.replace(at, 2, "* /");
  return out;
}

config::Json loop_json(control::Loop l, const control::LadrcGains<double>& g) {
  return {{"order", control::loop_order(l)}, {"b0", g.b0}, {"w0", g.w0}, {"wc", g.wc}};
}

}  // namespace

config::Json gains_json(const config::Job& job, const TuneOutcome& outcome) {
  config::Json controllers = config::Json::object(), fixed = config::Json::object();
  for (control::Loop l : control::kAllLoops) {
    const int i = control::loop_index(l);
    config::Json entry = loop_json(l, outcome.gains[i]);
    if (!outcome.tuned_by[i].empty()) {
      entry["cascade"] = outcome.tuned_by[i];
      controllers[control::loop_name(l)] = entry;
    } else {
      fixed[control::loop_name(l)] = entry;
    }
  }
  config::Json stages = config::Json::array();
  for (const StageOutcome& s : outcome.stages) {
    stages.push_back({{"name", s.name},
                      {"cost_before", s.cost_before},
                      {"cost_after", s.cost_after},
                      {"improved", s.improved},
                      {"evaluations", s.summary.evaluations},
                      {"iterations", s.summary.iterations},
                      {"stop_reason", optimizer::to_string(s.summary.stop_reason)},
                      {"seed", s.seed}});
  }
  const config::StageSpec& first = job.stages.front();
  return {{"format", "ladrc-gains"},
          {"version", 1},
          {"controllers", controllers},
          {"fixed", fixed},
          // The job's airframe of record, pasteable as a job's "plant" block: what the gains
          // were tuned for, and what simulate and report fly them on (docs/jobs.md).
          {"airframe", config::plant_json(job.plant)},
          {"cost",
           {{"criterion", objectives::criterion_name(first.cost.criterion)},
            {"ensemble", objectives::aggregate_name(first.ensemble.aggregate)},
            {"stages", stages}}},
          {"optimizer",
           {{"name", first.optimizer.name},
            {"swarm_size", first.optimizer.pso.swarm_size},
            {"iterations", first.optimizer.stop.iterations},
            {"budget", first.optimizer.stop.budget},
            {"c1", first.optimizer.pso.c1},
            {"c2", first.optimizer.pso.c2},
            {"initial_step", first.optimizer.sd.initial_step}}},
          {"job",
           {{"name", job.name},
            {"source", job.source},
            {"sample_time", job.plant.sample_time},
            {"eso", control::name_of(control::kEsoDiscretisationNames, job.eso)},
            {"initial_gains", job.initial_gains_source}}},
          {"provenance",
           {{"tool_version", output::kToolVersion},
            {"seed", job.seed},
            // The setting, not the count, and no wall time: the file is the result of the
            // job and seed, byte-identical however many threads or ranks computed it.
            {"threads", outcome.threads_setting},
            {"evaluations", outcome.evaluations}}}};
}

// A margin for table.md: "inf" where the loop never reaches the crossing that defines it.
std::string margin_cell(const std::optional<double>& v, const char* format) {
  if (!v) return "inf";
  char cell[32];
  std::snprintf(cell, sizeof cell, format, *v);
  return cell;
}

// Phase margin, gain margins and bandwidth of a loop, as table.md's last three columns.
std::string margin_cells(const objectives::LoopMargins& m) {
  if (!m.stable) return "unstable | unstable | unstable";
  std::string gain = margin_cell(m.gain_margin_upper_db, "%.1f");
  if (m.gain_margin_lower_db) gain += " / " + margin_cell(m.gain_margin_lower_db, "%.1f");
  return margin_cell(m.phase_margin_deg, "%.1f") + " | " + gain + " | " + margin_cell(m.bandwidth_rad_s, "%.3g");
}

namespace {

std::string number_cell(double v) {
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.6g", v);
  return cell;
}

// Below table.md's table: what "validated" means, and per stage the final gains' training
// cost beside their validated cost and the job-initial gains' validated cost.
std::string validation_paragraph(const ValidationOutcome& v) {
  if (!v.enabled()) return "\nValidation off: " + v.off_reason + ".\n";
  std::ostringstream out;
  out << "\nValidated: the stage's cost on " << v.seeds.size()
      << " noise seeds the optimiser never saw (metrics.json \"validation\"); a scenario without noise is "
         "validated on its training flights. Final gains, training cost / validated cost (job-initial gains "
         "validated):";
  for (const StageValidationOutcome& s : v.stages)
    out << " " << s.stage << " " << number_cell(s.train_cost) << " / " << number_cell(s.final) << " ("
        << number_cell(s.job_initial) << ")" << (&s == &v.stages.back() ? "." : ";");
  std::size_t worse = 0;
  for (const StageValidationOutcome& s : v.stages) {
    for (const ScenarioValidation& sc : s.scenarios) worse += sc.worse_than_job_initial() ? 1 : 0;
  }
  if (worse > 0)
    out << " Warning: on " << worse
        << " scenario(s) the final gains validate worse than the job-initial gains (metrics.json "
           "\"worse_than_job_initial\").";
  out << "\n";
  return out.str();
}

}  // namespace

// A gain's table cell, marked when it sits on a wall of its box.
std::string gain_cell(double value, bool at_wall) {
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.4g%s", value, at_wall ? " †" : "");
  return cell;
}

// Beside a stage's cost after: why it did not fall, where it did not. The stage accepts on
// its guarded cost (docs/jobs.md), so it can take gains that cost it more on its own flights
// to undo a regression it was handed; unmarked, that reads as an improvement.
const char* stage_cost_note(const StageOutcome& s) {
  if (!s.improved) return " (no improvement: kept)";
  if (s.cost_after > s.cost_before) return " (higher: accepted to undo a regression on a guarded flight)";
  return "";
}

std::string table_markdown(const config::Job& job, const TuneOutcome& outcome) {
  const std::vector<GainAtWall> walls = gains_at_walls(job, outcome);
  const auto at_wall = [&](const std::string& stage, control::Loop l, objectives::GainField f) {
    for (const GainAtWall& w : walls) {
      if (w.stage == stage && w.loop == l && w.field == f) return true;
    }
    return false;
  };
  std::ostringstream out;
  out << "# Tuned LADRC gains: " << comment_safe(job.name) << "\n\n";
  out << "| cascade | loop | order | b0 | w0 [rad/s] | wc [rad/s] | stage cost before | stage cost after | "
         "validated after | phase margin [deg] | gain margin [dB] | bandwidth [rad/s] |\n";
  out << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  const bool validated = outcome.validation.enabled();
  char line[512];
  for (const StageOutcome& s : outcome.stages) {
    for (control::Loop l : s.loops) {
      const auto& g = s.after[control::loop_index(l)];
      using objectives::GainField;
      std::snprintf(
          line, sizeof line, "| %s | %s | %d | %s | %s | %s | %.6g | %.6g%s | ", s.name.c_str(), control::loop_name(l),
          control::loop_order(l), gain_cell(g.b0, at_wall(s.name, l, GainField::kB0)).c_str(),
          gain_cell(g.w0, at_wall(s.name, l, GainField::kW0)).c_str(),
          gain_cell(g.wc, at_wall(s.name, l, GainField::kWc)).c_str(), s.cost_before, s.cost_after, stage_cost_note(s));
      out << line << (validated ? number_cell(s.validated_after) : std::string("off")) << " | "
          << margin_cells(objectives::tuned_loop_margins(job.plant, s.after, job.eso, l)) << " |\n";
    }
  }
  out << validation_paragraph(outcome.validation);
  out << "\nMargins: each loop alone on its nominal plant, sampled as it flies (docs/model.md, \"Loop "
         "margins\"); gain margin upper / lower where the loop is conditionally stable, inf where L never "
         "crosses.\n";
  if (!walls.empty()) {
    out << "\n† On a wall of its search box (within " << 100.0 * kWallTolerance
        << " % of an edge in the box's search scale): the box, not the flights, chose this value; widen the box "
           "or say why the wall is physical (docs/jobs.md, \"Box walls\"; metrics.json \"at_bound\").\n";
  }
  out << "\n" << outcome.evaluations << " evaluations on ";
  if (outcome.ranks > 1) {
    out << outcome.layout;
  } else {
    out << outcome.threads << " thread(s)";
  }
  out << " in ";
  std::snprintf(line, sizeof line, "%.2f", outcome.wall_seconds);
  out << line << " s";
  if (outcome.validation.enabled()) {
    std::snprintf(line, sizeof line, "%.2f", outcome.validation_seconds);
    out << " (" << line << " s of it on the validation flights)";
  }
  out << "; seed " << job.seed << "; ladrc-tune " << output::kToolVersion << ".\n";
  return out.str();
}

std::string table_csv(const TuneOutcome& outcome) {
  std::string out = "cascade,loop,order,b0,w0,wc,stage_cost_before,stage_cost_after\n";
  for (const StageOutcome& s : outcome.stages) {
    for (control::Loop l : s.loops) {
      const auto& g = s.after[control::loop_index(l)];
      out += s.name + "," + control::loop_name(l) + "," + std::to_string(control::loop_order(l)) + "," + number(g.b0) +
             "," + number(g.w0) + "," + number(g.wc) + "," + number(s.cost_before) + "," + number(s.cost_after) + "\n";
    }
  }
  return out;
}

std::string gains_header(const config::Job& job, const TuneOutcome& outcome) {
  // Every identifier below is either fixed here, a loop name from control/loops.hpp, or the
  // job's header_namespace, which the job loader accepts only as a C++ identifier. The
  // header includes nothing, so any build can read it; kTuned has the shape the runtime's
  // control/tuned_cascade.hpp configures a cascade from (docs/integration.md).
  const plant::QuadrotorParams& p = job.plant;
  const bool euler = job.eso == control::EsoDiscretisation::kEuler;
  std::ostringstream out;
  out << "// Generated by ladrc-tune " << output::kToolVersion << " from job \"" << comment_safe(job.name)
      << "\" (seed " << job.seed << "). Regenerate rather than edit.\n"
      << "// Gains were tuned for the sample time kSampleTime; see docs/integration.md before running at another "
         "rate.\n"
      << "// Configure the runtime with ladrc::control::configure_tuned(cascade, " << job.header_namespace
      << "::kTuned).\n"
      << "#pragma once\n\n"
      << "namespace " << job.header_namespace << " {\n\n"
      << "struct LadrcLoopGains {\n"
      << "  int order;  // plant order the loop was designed for (1 or 2)\n"
      << "  double b0;  // input gain estimate\n"
      << "  double w0;  // observer bandwidth [rad/s]\n"
      << "  double wc;  // controller bandwidth [rad/s]\n"
      << "};\n\n"
      << "// The airframe the job tuned for (gains.json \"airframe\"): the controller's nominal model (limits,\n"
      << "// hover thrust and mixer come from its first nine fields), then what the motors and sensors add.\n"
      << "struct Airframe {\n"
      << "  double mass;             // m [kg]\n"
      << "  double gravity;          // g [m/s^2]\n"
      << "  double arm_length;       // l [m]\n"
      << "  double thrust_coeff;     // C_T [N s^2/rad^2]\n"
      << "  double torque_coeff;     // C_M [N m s^2/rad^2]\n"
      << "  double inertia_x;        // Jx [kg m^2]\n"
      << "  double inertia_y;        // Jy [kg m^2]\n"
      << "  double inertia_z;        // Jz [kg m^2]\n"
      << "  double rotor_speed_max;  // w_max [rad/s]\n"
      << "  double rotor_speed_min;  // w_min [rad/s], idle (0: none)\n"
      << "  double rotor_inertia;    // Jrz [kg m^2]\n"
      << "  double motor_time_constant;  // tau_m [s], first-order rotor lag (0: none)\n"
      << "  double rotor_accel_max;  // |dw/dt| limit [rad/s^2] of a lagging rotor (0: none)\n"
      << "  int measurement_delay;   // whole control periods between measurement and command\n"
      << "};\n\n"
      << "inline constexpr double kSampleTime = " << number(p.sample_time) << ";  // [s]\n"
      << "inline constexpr bool kEulerObserver = " << (euler ? "true" : "false")
      << ";  // false: exact zero-order-hold ESO\n"
      << "inline constexpr Airframe kAirframe{" << number(p.mass) << ", " << number(p.gravity) << ", "
      << number(p.arm_length) << ", " << number(p.thrust_coeff) << ", " << number(p.torque_coeff) << ", "
      << number(p.inertia_x) << ", " << number(p.inertia_y) << ", " << number(p.inertia_z) << ", "
      << number(p.max_rotor_speed()) << ", " << number(p.rotor_speed_min) << ", " << number(p.rotor_inertia) << ", "
      << number(p.motor_time_constant) << ", " << number(p.rotor_accel_max) << ", " << p.measurement_delay << "};\n\n";
  for (control::Loop l : control::kAllLoops) {
    const int i = control::loop_index(l);
    const auto& g = outcome.gains[i];
    out << "inline constexpr LadrcLoopGains " << control::loop_name(l) << "{" << control::loop_order(l) << ", "
        << number(g.b0) << ", " << number(g.w0) << ", " << number(g.wc) << "};  // "
        << (outcome.tuned_by[i].empty() ? std::string("fixed (not tuned)") : "tuned in stage " + outcome.tuned_by[i])
        << "\n";
  }
  out << "\n// In ladrc::control::Loop order: x, y, z, vx, vy, vz, theta, phi, psi.\n"
      << "inline constexpr LadrcLoopGains kAllLoops[9] = {x, y, z, vx, vy, vz, theta, phi, psi};\n\n"
      << "// Everything the runtime needs, in one object.\n"
      << "struct TunedController {\n"
      << "  double sample_time;  // [s]\n"
      << "  bool euler_observer;\n"
      << "  Airframe airframe;\n"
      << "  LadrcLoopGains loops[9];  // kAllLoops\n"
      << "};\n"
      << "inline constexpr TunedController kTuned{kSampleTime, kEulerObserver, kAirframe,\n"
      << "                                        {x, y, z, vx, vy, vz, theta, phi, psi}};\n\n"
      << "}  // namespace " << job.header_namespace << "\n";
  return out.str();
}

std::string history_csv(const TuneOutcome& outcome) {
  std::string out = "stage,iteration,evaluations,best,mean,wall_seconds\n";
  for (const StageOutcome& s : outcome.stages) {
    for (const optimizer::IterationRecord& r : s.summary.history) {
      out += s.name + "," + std::to_string(r.iteration) + "," + std::to_string(r.evaluations) + "," +
             number(r.best_cost) + "," + number(r.mean_cost) + "," + number(r.wall_seconds) + "\n";
    }
  }
  return out;
}

namespace {

config::Json stats_json(const ValidationStats& s) {
  return {{"mean", s.mean}, {"p90", s.p90}, {"worst", s.worst}, {"best", s.best}};
}

// metrics.json's "validation" (docs/jobs.md, "Validation").
config::Json validation_json(const ValidationOutcome& v) {
  config::Json stages = config::Json::array(), worse = config::Json::array();
  for (const StageValidationOutcome& s : v.stages) {
    config::Json scenarios = config::Json::array();
    for (const ScenarioValidation& sc : s.scenarios) {
      scenarios.push_back({{"scenario", sc.scenario},
                           {"weight", sc.weight},
                           {"unseen", sc.unseen},
                           {"flights", sc.flights},
                           {"train_cost", sc.train_cost},
                           {"final", stats_json(sc.final)},
                           {"job_initial", stats_json(sc.job_initial)},
                           {"stage_tuned", stats_json(sc.stage_tuned)}});
      if (sc.worse_than_job_initial())
        worse.push_back({{"stage", s.stage},
                         {"scenario", sc.scenario},
                         {"final_mean", sc.final.mean},
                         {"job_initial_mean", sc.job_initial.mean}});
    }
    stages.push_back({{"stage", s.stage},
                      {"train_cost", s.train_cost},
                      {"cost_final", s.final},
                      {"cost_job_initial", s.job_initial},
                      {"cost_stage_tuned", s.stage_tuned},
                      {"scenarios", scenarios}});
  }
  config::Json out = {{"seeds", v.seeds}, {"stages", stages}, {"worse_than_job_initial", worse}};
  if (!v.enabled()) {
    out["off"] = v.off_reason;
  } else {
    const std::vector<std::string> seen = v.seen_only();
    std::size_t entries = 0;
    for (const StageValidationOutcome& s : v.stages) entries += s.scenarios.size();
    if (!seen.empty()) {
      out["note"] = seen.size() == entries
                        ? std::string(
                              "no scenario of the job has noise: it is validated on its variants only, which "
                              "are its training flights (\"unseen\": false)")
                        : std::string(
                              "scenarios without noise are validated on their training flights "
                              "(\"unseen\": false)");
    }
  }
  return out;
}

}  // namespace

config::Json metrics_json(const config::Job& job, const TuneOutcome& outcome) {
  config::Json stages = config::Json::array();
  for (const StageOutcome& s : outcome.stages) {
    config::Json scenarios = config::Json::array();
    for (std::size_t i = 0; i < s.scenario_names.size(); ++i) {
      simulation::Scenario named;
      named.name = s.scenario_names[i];
      scenarios.push_back(
          {{"scenario", s.scenario_names[i]},
           {"weight", s.scenario_weights[i]},
           {"job_initial", output::metrics_to_json(s.metrics_job_initial[i], named, s.scenario_costs_job_initial[i])},
           {"stage_entry", output::metrics_to_json(s.metrics_before[i], named, s.scenario_costs_before[i])},
           {"stage_tuned", output::metrics_to_json(s.metrics_after[i], named, s.scenario_costs_after[i])},
           {"final", output::metrics_to_json(s.metrics_final[i], named, s.scenario_costs_final[i])}});
    }
    stages.push_back({{"stage", s.name},
                      {"cost_job_initial", s.cost_job_initial},
                      {"cost_before", s.cost_before},
                      {"cost_after", s.cost_after},
                      {"cost_final", s.cost_final},
                      {"scenarios", scenarios}});
  }
  config::Json margins = config::Json::object();
  const auto final_margins = objectives::cascade_margins(job.plant, outcome.gains, job.eso);
  const auto or_null = [](const std::optional<double>& v) { return v ? config::Json(*v) : config::Json(nullptr); };
  for (const control::Loop l : control::kAllLoops) {
    const objectives::LoopMargins& m = final_margins[control::loop_index(l)];
    margins[control::loop_name(l)] = {{"stable", m.stable},
                                      {"gain_margin_upper_db", or_null(m.gain_margin_upper_db)},
                                      {"gain_margin_lower_db", or_null(m.gain_margin_lower_db)},
                                      {"phase_margin_deg", or_null(m.phase_margin_deg)},
                                      {"crossover_rad_s", or_null(m.crossover_rad_s)},
                                      {"delay_margin_s", or_null(m.delay_margin_s)},
                                      {"bandwidth_rad_s", or_null(m.bandwidth_rad_s)}};
  }
  config::Json at_bound = config::Json::array();
  for (const GainAtWall& w : gains_at_walls(job, outcome)) {
    at_bound.push_back({{"stage", w.stage},
                        {"loop", control::loop_name(w.loop)},
                        {"gain", objectives::gain_field_name(w.field)},
                        {"value", w.value},
                        {"lower", w.lower},
                        {"upper", w.upper},
                        {"position", w.position},
                        {"wall", w.upper_wall ? "upper" : "lower"}});
  }
  return {{"stages", stages},
          {"margins", margins},
          {"at_bound", at_bound},
          {"validation", validation_json(outcome.validation)}};
}

const std::vector<std::string>& tune_output_names() {
  static const std::vector<std::string> names = {"gains.json", "table.md",    "table.csv",
                                                 "gains.hpp",  "history.csv", "metrics.json"};
  return names;
}

namespace {

// An output name or checkpoint.json occupied by something tune does not replace.
void check_tune_directory(const std::string& dir, const std::string& flag) {
  output::check_file_set(dir, tune_output_names(), flag);
  const std::string checkpoint = Checkpoint::path_in(dir);
  struct stat st {};
  if (::lstat(checkpoint.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw config::InputError(flag + " " + checkpoint + ": exists and is " + output::file_type_name(st.st_mode) +
                             "; tune replaces only its own outputs: remove it or choose another --out");
}

}  // namespace

std::optional<output::DirectoryLock> lock_tune_directory(const std::string& dir, const std::string& flag) {
  check_tune_directory(dir, flag);
  struct stat st {};
  const std::string lock_file = (std::filesystem::path(dir) / output::DirectoryLock::kFileName).string();
  if (::lstat(lock_file.c_str(), &st) != 0) return std::nullopt;
  return std::optional<output::DirectoryLock>(std::in_place, dir, flag, output::DirectoryLock::Holder::kRecordLater);
}

void settle_tune_directory(output::DirectoryLock& lock, const std::string& dir) {
  lock.record_holder();
  std::vector<std::string> names = tune_output_names();
  names.push_back("checkpoint.json");
  output::remove_stale_generations(dir, names);
}

output::DirectoryLock claim_tune_directory(const std::string& dir, const std::string& flag) {
  check_tune_directory(dir, flag);
  output::prepare_output_directory(dir, flag);
  output::DirectoryLock lock(dir, flag, output::DirectoryLock::Holder::kRecordLater);
  settle_tune_directory(lock, dir);
  return lock;
}

void write_tune_outputs(const std::string& dir, const config::Job& job, const TuneOutcome& outcome,
                        const Checkpoint& checkpoint) {
  const std::vector<std::string>& names = tune_output_names();
  output::commit_file_set(dir, {{names[0], gains_json(job, outcome).dump(2) + "\n"},
                                {names[1], table_markdown(job, outcome)},
                                {names[2], table_csv(outcome)},
                                {names[3], gains_header(job, outcome)},
                                {names[4], history_csv(outcome)},
                                {names[5], metrics_json(job, outcome).dump(2) + "\n"}});
  // Only now may the checkpoint say complete: a kill before this line leaves it incomplete
  // with every batch logged, and a resume replays them without flying and commits again.
  checkpoint.save(dir);
}

}  // namespace ladrc::tuning

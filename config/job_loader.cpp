#include "config/job_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "config/airframe_file.hpp"
#include "config/flown_sample_time.hpp"
#include "config/gains_file.hpp"
#include "config/header_namespace.hpp"
#include "config/input_error.hpp"
#include "config/input_file.hpp"
#include "config/job_files.hpp"
#include "config/overrides_loader.hpp"
#include "config/plant_overrides.hpp"
#include "config/scenario_loader.hpp"
#include "config/stage_loader.hpp"
#include "config/validation_loader.hpp"

namespace ladrc::config {
namespace {

void parse_initial_gains(ObjectReader& r, Job& job, const std::string& base_dir) {
  job.initial_gains = hand_picked_gains().ladrc;
  job.initial_gains_source = "hand_picked";
  const Json* v = r.any("initial_gains");
  if (!v) return;
  if (v->is_string() && v->get<std::string>() == "hand_picked") return;
  if (!v->is_string()) {
    r.issues().add(r.pointer("initial_gains"), "must be \"hand_picked\" or a gains file path, got " + describe(*v));
    return;
  }
  const std::string file = v->get<std::string>();
  std::optional<JobFile> text;
  try {
    text = read_job_file(file, base_dir);
  } catch (const InputError& e) {
    r.issues().add(r.pointer("initial_gains"), e.what());
    return;
  }
  if (!text) {
    r.issues().add(r.pointer("initial_gains"), "gains file \"" + file + "\" not found");
    return;
  }
  try {
    const GainsFile g = overlay(hand_picked_gains(), parse_gains(parse_json_text(text->text, file), file));
    job.initial_gains = g.ladrc;
    job.initial_gains_source = file;
    job.inputs.push_back({text->path, fnv1a64(text->text)});
  } catch (const InputError& e) {
    r.issues().add(r.pointer("initial_gains"), e.what());
  } catch (const Json::exception& e) {
    r.issues().add(r.pointer("initial_gains"), "gains file \"" + file + "\" is not valid JSON: " + e.what());
  }
}

void parse_stages(ObjectReader& r, const StageSettings& defaults, const std::string& base_dir, Job& job) {
  const Json* stages = r.array("stages");
  if (!stages) {
    if (!r.has("stages")) r.issues().add("/stages", "is required: an ordered list of stages");
    return;
  }
  if (stages->empty()) {
    r.issues().add("/stages", "must list at least one stage");
    return;
  }
  for (std::size_t i = 0; i < stages->size(); ++i) {
    ObjectReader s((*stages)[i], child_pointer(r.pointer("stages"), i), r.issues());
    if (!s.valid()) continue;
    StageSpec stage = parse_stage(s, i, StageContext{defaults, job.plant, base_dir, job.stages, job.inputs});
    job.stages.push_back(std::move(stage));
  }
}

double control_periods(const StageScenarioSpec& flight) {
  return std::round(flight.scenario.duration / flight.plant.sample_time);
}

// Every flight of a run is prepared once and kept (its references and noise, about 150
// bytes a period) while the run lasts: the training flights of every stage, and after each
// stage its validation flights. Counted here, so that validate refuses what would exhaust
// memory at the pointer that asks for it.
void check_work_limits(const Job& job, JsonIssues& issues) {
  double periods = 0.0;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    for (const StageScenarioSpec& f : job.stages[i].scenarios) periods += control_periods(f);
    if (periods > static_cast<double>(kMaxJobControlPeriods)) {
      std::ostringstream m;
      m << "the job's flights up to this stage fly " << periods << " control periods in all; a job may fly at most "
        << kMaxJobControlPeriods << " (each is kept in memory for the run): fewer variants or shorter scenarios";
      issues.add(child_pointer(child_pointer("/stages", i), "scenarios"), m.str());
      return;
    }
  }
  const double seeds = static_cast<double>(job.validation.noise_seeds.size());
  for (const StageSpec& stage : job.stages) {
    for (std::size_t f = 0; f < stage.scenarios.size(); ++f) {
      const StageScenarioSpec& flight = stage.scenarios[f];
      // A noisy entry is flown with every validation seed per variant of its first seed
      // (tuning/stage_validation.cpp), a quiet one on its training flights.
      const bool first_seed = stage.scenarios[f].scenario.noise.seed ==
                              std::find_if(stage.scenarios.begin(), stage.scenarios.end(), [&](const auto& o) {
                                return o.entry == flight.entry;
                              })->scenario.noise.seed;
      if (!flight.scenario.noise.enabled())
        periods += control_periods(flight);
      else if (first_seed)
        periods += seeds * control_periods(flight);
    }
  }
  if (periods > static_cast<double>(kMaxJobControlPeriods)) {
    std::ostringstream m;
    m << "with " << seeds << " validation seeds the job flies " << periods
      << " control periods in all (training and validation); a job may fly at most " << kMaxJobControlPeriods
      << ": fewer validation seeds";
    issues.add("/validation/noise_seeds", m.str());
  }
}

}  // namespace

Job parse_job(const std::string& text, const std::string& source, const std::string& base_dir) {
  JsonIssues issues(source);
  Job job;
  job.source = source;
  job.text = text;
  const Json json = parse_json_text(text, source);
  ObjectReader r(json, "", issues);
  if (!r.valid()) issues.throw_if_any();

  job.name = r.string("name", std::filesystem::path(source).stem().string());
  job.description = r.string("description", "");
  if (const Json* plant = r.any("plant"))
    job.plant = parse_job_plant(*plant, r.pointer("plant"), issues, base_dir, job.inputs, job.airframe_source);
  job.eso = r.enumerated("eso", "ESO discretisation", control::kEsoDiscretisationNames, job.eso);
  job.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, (1LL << 53)));
  job.threads = static_cast<int>(r.integer("threads", 0, 0, 1024));
  job.checkpoint_every = static_cast<int>(r.integer("checkpoint_every", job.checkpoint_every, 1, 1000000));
  job.header_namespace = r.string("header_namespace", job.header_namespace);
  if (const std::optional<std::string> problem = header_namespace_problem(job.header_namespace))
    issues.add(r.pointer("header_namespace"), *problem);
  parse_initial_gains(r, job, base_dir);
  r.read_object("no_regression", [&](ObjectReader& g) {
    job.no_regression_weight = g.non_negative("weight", job.no_regression_weight);
    // Bounded so that weight x stage cost x regression stays far from overflow.
    if (job.no_regression_weight > 1e9) {
      g.issues().add(g.pointer("weight"),
                     "must be in [0, 1e9] (0: off), got " + std::to_string(job.no_regression_weight));
      job.no_regression_weight = 0.0;
    }
  });
  // The job-level settings every stage starts from; a stage overrides them key by key.
  StageSettings defaults;
  defaults.optimizer.seed = job.seed;
  parse_overrides(r, defaults);
  parse_stages(r, defaults, base_dir, job);
  check_flown_sample_time(job, issues);
  job.plant_overrides = find_plant_overrides(job);
  parse_validation(r, job);  // after the stages: its seeds avoid theirs
  r.finish();
  if (issues.empty()) check_work_limits(job, issues);
  issues.throw_if_any();
  return job;
}

Job load_job(const std::string& path) {
  const std::filesystem::path absolute = std::filesystem::absolute(path);
  // The job's name and directory reach checkpoints and outputs.
  require_utf8_path(absolute.string(), "job file");
  const std::string text = read_text_file(path);  // names a missing, unreadable or special job file
  Job job = parse_job(text, path, absolute.parent_path().string());
  job.inputs.insert(job.inputs.begin(), InputFile{absolute.lexically_normal().string(), fnv1a64(text)});
  return job;
}

Job builtin_job() {
  const std::optional<std::string> text = embedded_config("paper.json");
  if (!text) throw std::logic_error("configs/paper.json was not embedded");
  Job job = parse_job(*text, kBuiltinJobName, "");
  job.inputs.insert(job.inputs.begin(), InputFile{kBuiltinJobName, fnv1a64(*text)});
  return job;
}

}  // namespace ladrc::config

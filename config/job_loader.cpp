#include "config/job_loader.hpp"

#include <filesystem>
#include <stdexcept>

#include "config/flown_sample_time.hpp"
#include "config/gains_file.hpp"
#include "config/header_namespace.hpp"
#include "config/input_error.hpp"
#include "config/job_files.hpp"
#include "config/overrides_loader.hpp"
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
  const std::optional<std::string> text = read_job_file(file, base_dir);
  if (!text) {
    r.issues().add(r.pointer("initial_gains"), "gains file \"" + file + "\" not found");
    return;
  }
  try {
    const GainsFile g = overlay(hand_picked_gains(), parse_gains(parse_json_text(*text, file), file));
    job.initial_gains = g.ladrc;
    job.initial_gains_source = file;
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
    StageSpec stage = parse_stage(s, i, StageContext{defaults, job.plant, base_dir, job.stages});
    job.stages.push_back(std::move(stage));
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
  r.read_object("plant", [&](ObjectReader& p) { job.plant = parse_plant_params(p, job.plant); });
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
  settle_flown_sample_time(job, issues);
  parse_validation(r, job);  // after the stages: its seeds avoid theirs
  r.finish();
  issues.throw_if_any();
  return job;
}

Job load_job(const std::string& path) {
  const std::string text = read_text_file(path);  // names a missing, unreadable or directory job
  const std::string dir = std::filesystem::absolute(path).parent_path().string();
  return parse_job(text, path, dir);
}

Job builtin_job() {
  const std::optional<std::string> text = embedded_config("paper.json");
  if (!text) throw std::logic_error("configs/paper.json was not embedded");
  return parse_job(*text, kBuiltinJobName, "");
}

}  // namespace ladrc::config

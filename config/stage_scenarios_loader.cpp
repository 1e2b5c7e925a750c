#include "config/stage_scenarios_loader.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>

#include "config/input_error.hpp"
#include "config/input_file.hpp"
#include "config/job_files.hpp"
#include "config/scenario_loader.hpp"

namespace ladrc::config {
namespace {

void add_variants(const simulation::Scenario& base, const plant::QuadrotorParams& plant, double weight,
                  std::size_t entry, ObjectReader& v, std::vector<StageScenarioSpec>& out) {
  // Cross product of the listed variations; a list that is absent contributes the base value.
  std::vector<std::uint64_t> seeds{base.noise.seed};
  std::vector<double> masses{base.variation.mass_scale}, inertias{base.variation.inertia_scale};
  auto numbers = [&](const char* key, std::vector<double>& into) {
    if (const Json* list = v.array(key)) {
      into.clear();
      for (std::size_t i = 0; i < list->size(); ++i) {
        const auto n = read_number((*list)[i], child_pointer(v.pointer(key), i), v.issues());
        if (n && *n > 0.0)
          into.push_back(*n);
        else if (n)
          v.issues().add(child_pointer(v.pointer(key), i), "must be positive");
      }
      if (list->empty()) v.issues().add(v.pointer(key), "must not be empty");
    }
  };
  if (const Json* list = v.array("noise_seeds")) {
    seeds.clear();
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Json& s = (*list)[i];
      if (s.is_number_unsigned() || (s.is_number_integer() && s.get<long long>() >= 0))
        seeds.push_back(s.get<std::uint64_t>());
      else
        v.issues().add(child_pointer(v.pointer("noise_seeds"), i),
                       "must be a non-negative integer, got " + describe(s));
    }
    if (list->empty()) v.issues().add(v.pointer("noise_seeds"), "must not be empty");
  }
  numbers("mass_scale", masses);
  numbers("inertia_scale", inertias);
  std::vector<std::vector<plant::RotorFault>> fault_sets{{}};
  if (const Json* list = v.array("rotor_faults")) {
    fault_sets.clear();
    if (list->empty())
      v.issues().add(v.pointer("rotor_faults"), "must not be empty (it lists alternatives; omit it for no fault)");
    for (std::size_t i = 0; i < list->size(); ++i) {
      ObjectReader f((*list)[i], child_pointer(v.pointer("rotor_faults"), i), v.issues());
      if (!f.valid()) continue;
      plant::RotorFault fault;
      fault.rotor = static_cast<int>(f.integer("rotor", 1, 1, 4));
      fault.alpha = f.non_negative("alpha", 1.0);
      if (fault.alpha > 1.0) f.issues().add(f.pointer("alpha"), "must be in [0, 1]");
      fault.start = f.non_negative("start", 0.0);
      f.finish();
      fault_sets.push_back({fault});
    }
  }
  v.finish();
  // Counted before any flight is made: 10^6 combinations would exhaust memory listing them.
  // The stage's earlier entries count too: many entries each under the limit must not add up
  // past it before the stage's total is checked.
  const double combinations = static_cast<double>(seeds.size()) * static_cast<double>(masses.size()) *
                              static_cast<double>(inertias.size()) * static_cast<double>(fault_sets.size());
  if (static_cast<double>(out.size()) + combinations > static_cast<double>(kMaxFlightsPerStage)) {
    v.issues().add(v.pointer(), "gives " + std::to_string(static_cast<long long>(combinations)) +
                                    " flights (the product of its lists' lengths) after the stage's " +
                                    std::to_string(out.size()) + " earlier ones; a stage may fly at most " +
                                    std::to_string(kMaxFlightsPerStage));
    return;
  }
  const bool many = combinations > 1;
  for (std::uint64_t seed : seeds) {
    for (double mass : masses) {
      for (double inertia : inertias) {
        for (const auto& faults : fault_sets) {
          StageScenarioSpec spec{base.name, base, plant, weight, entry};
          spec.scenario.noise.seed = seed;
          spec.scenario.variation.mass_scale = mass;
          spec.scenario.variation.inertia_scale = inertia;
          std::ostringstream name;
          name << base.name;
          if (many) name << "#seed=" << seed << ",mass=" << mass << ",inertia=" << inertia;
          for (const plant::RotorFault& f : faults) {
            spec.scenario.faults.add(f);
            name << ",rotor" << f.rotor << "=" << f.alpha << "@" << f.start;
          }
          spec.name = name.str();
          // The name keys the noise stream: variants with the same seed share it.
          spec.scenario.name = base.name;
          out.push_back(std::move(spec));
        }
      }
    }
  }
}

}  // namespace

void parse_stage_scenarios(const Json& list, const std::string& pointer, JsonIssues& issues,
                           const std::string& base_dir, const plant::QuadrotorParams& job_plant,
                           std::vector<StageScenarioSpec>& out, std::vector<InputFile>& inputs) {
  if (!list.is_array()) {
    issues.add(pointer, "must be an array of scenario files, got " + describe(list));
    return;
  }
  if (list.empty()) issues.add(pointer, "must name at least one scenario");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = child_pointer(pointer, i);
    if (out.size() >= kMaxFlightsPerStage) {
      issues.add(at, "the stage already flies " + std::to_string(out.size()) + " flights, the most a stage may fly");
      return;
    }
    std::string file;
    double weight = 1.0;
    std::optional<ObjectReader> entry;
    if (list[i].is_string()) {
      file = list[i].get<std::string>();
    } else {
      entry.emplace(list[i], at, issues);
      if (!entry->valid()) continue;
      file = entry->string("file", "");
      if (!entry->has("file")) issues.add(entry->pointer("file"), "is required (a scenario file relative to the job)");
      weight = entry->positive("weight", 1.0);
    }
    if (file.empty()) {
      // Skipped silently, the entry left the stage without this flight (or any).
      if (!entry || entry->has("file"))
        issues.add(entry ? entry->pointer("file") : at, "must name a scenario file (relative to the job), got \"\"");
      if (entry) entry->finish();
      continue;
    }
    std::optional<JobFile> text;
    try {
      text = read_job_file(file, base_dir);
    } catch (const InputError& e) {
      issues.add(entry ? entry->pointer("file") : at, e.what());
      if (entry) entry->finish();
      continue;
    }
    if (!text) {
      const std::vector<std::string> known = embedded_config_paths();
      std::string message = "scenario file \"" + file + "\" not found" +
                            (base_dir.empty() ? " among the built-in configs" : " (relative to " + base_dir + ")");
      if (auto s = did_you_mean(file, known)) {
        // A job copied out of configs/ names the shipped scenarios by their relative paths:
        // suggesting the same name back would not help.
        if (*s == file && !base_dir.empty())
          message +=
              " (the built-in configs have a file of that name, but paths in a job file are relative to the job file: "
              "give the scenario's path)";
        else
          message += " (did you mean \"" + *s + "\"?)";
      }
      issues.add(entry ? entry->pointer("file") : at, message);
      if (entry) entry->finish();
      continue;
    }
    Json json;
    try {
      json = parse_json_text(text->text, file);  // names the line and field of a syntax error
    } catch (const InputError& e) {
      issues.add(at, std::string("scenario file is not valid JSON: ") + e.what());
      if (entry) entry->finish();
      continue;
    }
    // The scenario's own problems are reported against its own file.
    JsonIssues scenario_issues(file);
    const std::string stem = std::filesystem::path(file).stem().string();
    simulation::Scenario scenario = parse_scenario(json, "", scenario_issues, stem);
    plant::QuadrotorParams plant = job_plant;
    if (json.is_object() && json.contains("plant")) {
      ObjectReader pr(json["plant"], "/plant", scenario_issues);
      if (pr.valid()) {
        plant = parse_plant_params(pr, plant);
        pr.finish();
      }
    }
    if (scenario_issues.empty()) check_control_periods(scenario, plant, "", scenario_issues);
    for (const std::string& m : scenario_issues.messages()) issues.add(at, "in " + file + ": " + m);
    if (!scenario_issues.empty()) {
      if (entry) entry->finish();
      continue;
    }
    if (entry && entry->has("variants")) {
      if (auto v = entry->object("variants")) add_variants(scenario, plant, weight, i, *v, out);
    } else {
      if (entry) entry->mark_known("variants");
      out.push_back({scenario.name, scenario, plant, weight, i});
    }
    if (entry) entry->finish();
    const InputFile read{text->path, fnv1a64(text->text)};
    if (std::none_of(inputs.begin(), inputs.end(),
                     [&](const InputFile& f) { return f.path == read.path && f.hash == read.hash; }))
      inputs.push_back(read);
  }
  if (out.size() > kMaxFlightsPerStage)
    issues.add(pointer, "gives " + std::to_string(out.size()) + " flights; a stage may fly at most " +
                            std::to_string(kMaxFlightsPerStage));
}

}  // namespace ladrc::config

#include "config/job_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/embedded_config_files.hpp"
#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/scenario_loader.hpp"
#include "optimizer/enums.hpp"

namespace ladrc::config {
namespace {

using control::Loop;

std::vector<std::string> loop_names() {
  std::vector<std::string> names;
  for (Loop l : control::kAllLoops) names.emplace_back(control::loop_name(l));
  return names;
}

std::optional<std::string> embedded_config(std::string_view relative) {
  for (const auto& f : embedded::config_files) {
    if (f.path == relative) return std::string(f.content);
  }
  return std::nullopt;
}

// Reads a file of the job: from disk relative to the job, or from the embedded configs.
std::optional<std::string> read_job_file(const std::string& relative, const std::string& base_dir) {
  if (base_dir.empty()) {
    std::string key = relative;
    if (key.rfind("./", 0) == 0) key = key.substr(2);
    return embedded_config(key);
  }
  const std::filesystem::path path = std::filesystem::path(relative).is_absolute()
                                         ? std::filesystem::path(relative)
                                         : std::filesystem::path(base_dir) / relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void parse_cost(ObjectReader& r, objectives::CostSpec& c) {
  const std::string criterion = r.string("criterion", objectives::criterion_name(c.criterion));
  if (!objectives::criterion_from_name(criterion, c.criterion))
    add_unknown_name(r.issues(), r.pointer("criterion"), "criterion", criterion, {"itae", "iae", "ise", "itse"});
  if (auto w = r.object("weights")) {
    // Listing weights names the channels that count: the others get 0.
    for (int i = 0; i < simulation::kChannelCount; ++i)
      c.weights[i] = w->non_negative(simulation::kChannelNames[i], 0.0);
    w->finish();
  }
  c.overshoot_weight = r.non_negative("overshoot_weight", c.overshoot_weight);
  c.settling_weight = r.non_negative("settling_weight", c.settling_weight);
  c.effort_weight = r.non_negative("effort_weight", c.effort_weight);
  c.saturation_weight = r.non_negative("saturation_weight", c.saturation_weight);
  c.divergence_penalty = r.positive("divergence_penalty", c.divergence_penalty);
  for (const std::string& e : c.validate()) {
    const auto colon = e.find(':');
    r.issues().add(r.pointer(e.substr(0, colon)), e.substr(colon + 2));
  }
}

void parse_ensemble(ObjectReader& r, objectives::EnsembleSpec& e) {
  const std::string aggregate = r.string("aggregate", objectives::aggregate_name(e.aggregate));
  if (!objectives::aggregate_from_name(aggregate, e.aggregate))
    add_unknown_name(r.issues(), r.pointer("aggregate"), "aggregate", aggregate, {"mean", "worst", "cvar"});
  e.cvar_alpha = r.positive("cvar_alpha", e.cvar_alpha);
  if (e.cvar_alpha > 1.0)
    r.issues().add(r.pointer("cvar_alpha"), "must be in (0, 1], got " + std::to_string(e.cvar_alpha));
}

void parse_fault_processor(ObjectReader& r, std::optional<simulation::FaultProcessorSpec>& spec) {
  simulation::FaultProcessorSpec s = spec.value_or(simulation::FaultProcessorSpec{});
  s.enabled = r.boolean("enabled", s.enabled);
  s.filter_tau = r.non_negative("filter_tau", s.filter_tau);
  if (s.filter_tau > 10.0)
    r.issues().add(r.pointer("filter_tau"),
                   "must be a time in [0, 10] s (0: unfiltered), got " + std::to_string(s.filter_tau));
  spec = s;
}

void parse_constraints(ObjectReader& r, objectives::StageConstraints& c) {
  c.w0_over_wc_min = r.non_negative("w0_over_wc_min", c.w0_over_wc_min);
  c.inner_over_outer_min = r.non_negative("inner_over_outer_min", c.inner_over_outer_min);
}

// JSON key of each optimizer option, for validate()'s dotted field names.
const std::pair<const char*, const char*> kOptimizerKeys[] = {
    {"optimizer", "name"},
    {"stop.max_iterations", "iterations"},
    {"stop.max_evaluations", "budget"},
    {"stop.target_cost", "target"},
    {"stop.stall_iterations", "stall_iterations"},
    {"stop.stall_tolerance", "stall_tolerance"},
    {"pso.swarm_size", "swarm_size"},
    {"pso.c1", "c1"},
    {"pso.c2", "c2"},
    {"pso.inertia_start", "inertia_start"},
    {"pso.inertia_end", "inertia_end"},
    {"pso.velocity_clamp", "velocity_clamp"},
    {"pso.neighbours", "neighbours"},
    {"pso.growth_start", "growth_start"},
    {"pso.growth_end", "growth_end"},
    {"sd.initial_step", "initial_step"},
    {"sd.max_iterations", "descent_iterations"},
    {"sd.fd_step", "fd_step"},
    {"sd.max_expansions", "descent_expansions"},
    {"hpso.descent_share", "descent_share"},
};

void parse_optimizer(ObjectReader& r, optimizer::OptimizerOptions& o) {
  o.optimizer = r.string("name", o.optimizer);
  o.stop.max_iterations =
      static_cast<std::size_t>(r.integer("iterations", static_cast<long long>(o.stop.max_iterations), 0, 1000000));
  o.stop.max_evaluations =
      static_cast<std::size_t>(r.integer("budget", static_cast<long long>(o.stop.max_evaluations), 0, 1000000000));
  if (r.has("target")) o.stop.target_cost = r.number("target", o.stop.target_cost);
  o.stop.stall_iterations = static_cast<std::size_t>(
      r.integer("stall_iterations", static_cast<long long>(o.stop.stall_iterations), 0, 1000000));
  o.stop.stall_tolerance = r.non_negative("stall_tolerance", o.stop.stall_tolerance);
  o.pso.swarm_size =
      static_cast<std::size_t>(r.integer("swarm_size", static_cast<long long>(o.pso.swarm_size), 2, 100000));
  o.pso.c1 = r.non_negative("c1", o.pso.c1);
  o.pso.c2 = r.non_negative("c2", o.pso.c2);
  if (r.has("inertia")) {
    const std::string s = r.string("inertia", "");
    if (auto v = optimizer::parse_inertia_schedule(s))
      o.pso.inertia = *v;
    else
      add_unknown_name(r.issues(), r.pointer("inertia"), "inertia schedule", s, optimizer::inertia_schedule_names());
  }
  o.pso.inertia_start = r.non_negative("inertia_start", o.pso.inertia_start);
  o.pso.inertia_end = r.non_negative("inertia_end", o.pso.inertia_end);
  o.pso.velocity_clamp = r.positive("velocity_clamp", o.pso.velocity_clamp);
  if (r.has("bounds")) {
    const std::string s = r.string("bounds", "");
    if (auto v = optimizer::parse_bound_handling(s))
      o.pso.bounds = *v;
    else
      add_unknown_name(r.issues(), r.pointer("bounds"), "bound handling", s, optimizer::bound_handling_names());
  }
  if (r.has("topology")) {
    const std::string s = r.string("topology", "");
    if (auto v = optimizer::parse_swarm_topology(s))
      o.pso.topology = *v;
    else
      add_unknown_name(r.issues(), r.pointer("topology"), "swarm topology", s, optimizer::swarm_topology_names());
  }
  o.pso.neighbours =
      static_cast<std::size_t>(r.integer("neighbours", static_cast<long long>(o.pso.neighbours), 1, 100000));
  o.pso.growth_start = r.non_negative("growth_start", o.pso.growth_start);
  o.pso.growth_end = r.positive("growth_end", o.pso.growth_end);
  // The descent keys set both descents, hpso's refinement and the `sd` optimiser's, which
  // otherwise keep their own defaults (docs/optimizer.md). Each key is read once.
  auto both = [&o](auto member, auto value) { o.sd.*member = o.hpso.descent.*member = value; };
  using SD = optimizer::SteepestDescentOptions;
  if (r.has("initial_step")) both(&SD::initial_step, r.positive("initial_step", o.sd.initial_step));
  if (r.has("descent_iterations")) {
    both(&SD::max_iterations, static_cast<std::size_t>(r.integer(
                                  "descent_iterations", static_cast<long long>(o.sd.max_iterations), 1, 100000)));
  }
  if (r.has("gradient")) {
    const std::string s = r.string("gradient", "");
    if (auto v = optimizer::parse_gradient_scheme(s))
      both(&SD::gradient, *v);
    else
      add_unknown_name(r.issues(), r.pointer("gradient"), "gradient scheme", s, optimizer::gradient_scheme_names());
  }
  if (r.has("fd_step")) both(&SD::fd_step, r.positive("fd_step", o.sd.fd_step));
  if (r.has("descent_expansions")) {
    both(&SD::max_expansions,
         static_cast<std::size_t>(r.integer("descent_expansions", static_cast<long long>(o.sd.max_expansions), 0, 60)));
  }
  o.hpso.resume_descent = r.boolean("resume_descent", o.hpso.resume_descent);
  o.hpso.descent_share = r.positive("descent_share", o.hpso.descent_share);
  o.hpso.carry_step = r.boolean("carry_step", o.hpso.carry_step);
}

void report_optimizer_issues(ObjectReader& r, const optimizer::OptimizerOptions& o) {
  for (const optimizer::OptionIssue& issue : o.validate()) {
    std::string key = issue.field;
    for (auto [dotted, json_key] : kOptimizerKeys) {
      if (issue.field == dotted) key = json_key;
    }
    if (issue.field == "optimizer") {
      add_unknown_name(r.issues(), r.pointer("name"), "optimizer", o.optimizer, optimizer::optimizer_names());
      continue;
    }
    r.issues().add(r.pointer(key), issue.rule + ", got " + issue.value);
  }
}

void parse_box(const Json& json, const std::string& pointer, JsonIssues& issues, ParameterBox& box) {
  if (!json.is_array() || json.size() != 2) {
    issues.add(pointer, "must be [lower, upper], got " + describe(json));
    return;
  }
  const auto lo = read_number(json[0], pointer + "/0", issues);
  const auto hi = read_number(json[1], pointer + "/1", issues);
  if (!lo || !hi) return;
  if (!(*lo < *hi)) {
    issues.add(pointer, "inverted or empty bounds: lower " + json[0].dump() + " must be below upper " + json[1].dump());
    return;
  }
  if (*lo <= 0.0) {
    issues.add(pointer + "/0", "gains must be positive: lower bound " + json[0].dump() + " must be > 0");
    return;
  }
  box.lower = *lo;
  box.upper = *hi;
}

optimizer::Scaling parse_scale(ObjectReader& r, optimizer::Scaling fallback) {
  if (!r.has("scale")) {
    r.mark_known("scale");
    return fallback;
  }
  const std::string s = r.string("scale", "");
  if (auto v = optimizer::parse_scaling(s)) return *v;
  add_unknown_name(r.issues(), r.pointer("scale"), "scale", s, optimizer::scaling_names());
  return fallback;
}

void add_variants(const simulation::Scenario& base, const plant::QuadrotorParams& plant, double weight, ObjectReader& v,
                  std::vector<StageScenarioSpec>& out) {
  // Cross product of the listed variations; a list that is absent contributes the base value.
  std::vector<std::uint64_t> seeds{base.noise.seed};
  std::vector<double> masses{base.variation.mass_scale}, inertias{base.variation.inertia_scale};
  auto numbers = [&](const char* key, std::vector<double>& into) {
    if (const Json* list = v.array(key)) {
      into.clear();
      for (std::size_t i = 0; i < list->size(); ++i) {
        const auto n = read_number((*list)[i], v.pointer(key) + "/" + std::to_string(i), v.issues());
        if (n && *n > 0.0)
          into.push_back(*n);
        else if (n)
          v.issues().add(v.pointer(key) + "/" + std::to_string(i), "must be positive");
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
        v.issues().add(v.pointer("noise_seeds") + "/" + std::to_string(i),
                       "must be a non-negative integer, got " + describe(s));
    }
    if (list->empty()) v.issues().add(v.pointer("noise_seeds"), "must not be empty");
  }
  numbers("mass_scale", masses);
  numbers("inertia_scale", inertias);
  std::vector<std::vector<plant::RotorFault>> fault_sets{{}};
  if (const Json* list = v.array("rotor_faults")) {
    fault_sets.clear();
    for (std::size_t i = 0; i < list->size(); ++i) {
      ObjectReader f((*list)[i], v.pointer("rotor_faults") + "/" + std::to_string(i), v.issues());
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
  const bool many = seeds.size() * masses.size() * inertias.size() * fault_sets.size() > 1;
  for (std::uint64_t seed : seeds) {
    for (double mass : masses) {
      for (double inertia : inertias) {
        for (const auto& faults : fault_sets) {
          StageScenarioSpec spec{base.name, base, plant, weight};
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

void parse_stage_scenarios(const Json& list, const std::string& pointer, JsonIssues& issues,
                           const std::string& base_dir, const plant::QuadrotorParams& job_plant,
                           std::vector<StageScenarioSpec>& out) {
  if (!list.is_array()) {
    issues.add(pointer, "must be an array of scenario files, got " + describe(list));
    return;
  }
  if (list.empty()) issues.add(pointer, "must name at least one scenario");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = pointer + "/" + std::to_string(i);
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
    if (file.empty()) continue;
    const std::optional<std::string> text = read_job_file(file, base_dir);
    if (!text) {
      std::vector<std::string> known;
      for (const auto& f : embedded::config_files) known.emplace_back(f.path);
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
      json = parse_json_text(*text, file);  // names the line and field of a syntax error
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
      if (auto v = entry->object("variants")) add_variants(scenario, plant, weight, *v, out);
    } else {
      if (entry) entry->mark_known("variants");
      out.push_back({scenario.name, scenario, plant, weight});
    }
    if (entry) entry->finish();
  }
}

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

bool valid_identifier(const std::string& s) {
  if (s.empty() || s.size() > 64 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

}  // namespace

std::array<ParameterBox, 3> default_box(control::Loop loop, const plant::QuadrotorParams& nominal) {
  const double b0 = objectives::nominal_b0(nominal)[control::loop_index(loop)];
  const auto box = [&](double w0_lo, double w0_hi, double wc_lo, double wc_hi) {
    return std::array<ParameterBox, 3>{ParameterBox{b0 / 10.0, b0 * 10.0}, ParameterBox{w0_lo, w0_hi},
                                       ParameterBox{wc_lo, wc_hi}};
  };
  switch (loop) {
    case Loop::kX:
    case Loop::kY:
    case Loop::kZ:
      return box(0.3, 30.0, 0.1, 10.0);
    case Loop::kVx:
    case Loop::kVy:
    case Loop::kVz:
      return box(1.0, 100.0, 0.3, 30.0);
    case Loop::kTheta:
    case Loop::kPhi:
    case Loop::kPsi:
      // w0 Ts up to 3: the ZOH observer stays stable there (docs/model.md).
      return box(3.0, 300.0, 1.0, 100.0);
  }
  return box(1.0, 100.0, 0.3, 30.0);
}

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
  if (auto p = r.object("plant")) {
    job.plant = parse_plant_params(*p, job.plant);
    p->finish();
  }
  const std::string eso = r.string("eso", "zoh");
  if (eso == "euler")
    job.eso = control::EsoDiscretisation::kEuler;
  else if (eso != "zoh")
    add_unknown_name(issues, "/eso", "ESO discretisation", eso, {"zoh", "euler"});
  job.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, (1LL << 53)));
  job.threads = static_cast<int>(r.integer("threads", 0, 0, 1024));
  job.checkpoint_every = static_cast<int>(r.integer("checkpoint_every", job.checkpoint_every, 1, 1000000));
  job.header_namespace = r.string("header_namespace", job.header_namespace);
  if (!valid_identifier(job.header_namespace))
    issues.add("/header_namespace",
               "must be a C++ identifier (letters, digits, _; not starting with a digit; at most 64), got \"" +
                   job.header_namespace + "\"");
  parse_initial_gains(r, job, base_dir);
  if (auto g = r.object("no_regression")) {
    job.no_regression_weight = g->non_negative("weight", job.no_regression_weight);
    // Bounded so that weight x stage cost x regression stays far from overflow.
    if (job.no_regression_weight > 1e9) {
      g->issues().add(g->pointer("weight"),
                      "must be in [0, 1e9] (0: off), got " + std::to_string(job.no_regression_weight));
      job.no_regression_weight = 0.0;
    }
    g->finish();
  }

  // Job-level defaults every stage starts from.
  objectives::CostSpec cost;
  objectives::EnsembleSpec ensemble;
  objectives::StageConstraints constraints;
  optimizer::OptimizerOptions optimizer_options;
  optimizer_options.seed = job.seed;
  if (auto c = r.object("cost")) {
    parse_cost(*c, cost);
    c->finish();
  }
  if (auto e = r.object("ensemble")) {
    parse_ensemble(*e, ensemble);
    e->finish();
  }
  if (auto c = r.object("constraints")) {
    parse_constraints(*c, constraints);
    c->finish();
  }
  std::optional<simulation::FaultProcessorSpec> fault_processor;
  if (auto f = r.object("fault_processor")) {
    parse_fault_processor(*f, fault_processor);
    f->finish();
  }
  if (auto o = r.object("optimizer")) {
    parse_optimizer(*o, optimizer_options);
    report_optimizer_issues(*o, optimizer_options);
    o->finish();
  }

  const Json* stages = r.array("stages");
  if (!stages) {
    if (!r.has("stages")) issues.add("/stages", "is required: an ordered list of stages");
  } else if (stages->empty()) {
    issues.add("/stages", "must list at least one stage");
  } else {
    for (std::size_t i = 0; i < stages->size(); ++i) {
      ObjectReader s((*stages)[i], "/stages/" + std::to_string(i), issues);
      if (!s.valid()) continue;
      StageSpec stage;
      stage.name = s.string("name", "stage" + std::to_string(i));
      if (!valid_identifier(stage.name))
        issues.add(s.pointer("name"), "must be an identifier (letters, digits, _), got \"" + stage.name + "\"");
      for (const StageSpec& earlier : job.stages) {
        if (earlier.name == stage.name) issues.add(s.pointer("name"), "duplicate stage name \"" + stage.name + "\"");
      }
      if (const Json* loops = s.array("loops")) {
        for (std::size_t k = 0; k < loops->size(); ++k) {
          const Json& l = (*loops)[k];
          const std::string at = s.pointer("loops") + "/" + std::to_string(k);
          if (!l.is_string()) {
            issues.add(at, "must be a loop name, got " + describe(l));
            continue;
          }
          const auto loop = control::loop_from_name(l.get<std::string>());
          if (!loop) {
            add_unknown_name(issues, at, "loop", l.get<std::string>(), loop_names());
            continue;
          }
          if (std::find(stage.loops.begin(), stage.loops.end(), *loop) != stage.loops.end()) {
            issues.add(at, "loop \"" + l.get<std::string>() + "\" listed twice");
            continue;
          }
          stage.loops.push_back(*loop);
        }
        if (loops->empty()) issues.add(s.pointer("loops"), "must list at least one loop");
      } else if (!s.has("loops")) {
        issues.add(s.pointer("loops"), "is required: the loops this stage tunes");
      }
      const optimizer::Scaling stage_scale = parse_scale(s, optimizer::Scaling::kLog);
      for (Loop l : stage.loops) stage.boxes[control::loop_index(l)] = default_box(l, job.plant);
      for (auto& boxes : stage.boxes) {
        for (ParameterBox& b : boxes) b.scaling = stage_scale;
      }
      if (auto bounds = s.object("bounds")) {
        for (Loop l : control::kAllLoops) {
          auto lb = bounds->object(control::loop_name(l));
          if (!lb) continue;
          if (std::find(stage.loops.begin(), stage.loops.end(), l) == stage.loops.end())
            issues.add(lb->pointer(), std::string("loop ") + control::loop_name(l) + " is not tuned by this stage");
          auto& boxes = stage.boxes[control::loop_index(l)];
          const optimizer::Scaling loop_scale = parse_scale(*lb, stage_scale);
          for (int f = 0; f < 3; ++f) {
            const char* key = objectives::gain_field_name(static_cast<objectives::GainField>(f));
            boxes[f].scaling = loop_scale;
            if (const Json* v = lb->any(key)) parse_box(*v, lb->pointer(key), issues, boxes[f]);
          }
          lb->finish();
        }
        bounds->finish();
      }
      stage.cost = cost;
      stage.ensemble = ensemble;
      stage.constraints = constraints;
      stage.optimizer = optimizer_options;
      stage.fault_processor = fault_processor;
      if (auto f = s.object("fault_processor")) {
        parse_fault_processor(*f, stage.fault_processor);
        f->finish();
      }
      if (auto c = s.object("cost")) {
        parse_cost(*c, stage.cost);
        c->finish();
      }
      if (auto e = s.object("ensemble")) {
        parse_ensemble(*e, stage.ensemble);
        e->finish();
      }
      if (auto c = s.object("constraints")) {
        parse_constraints(*c, stage.constraints);
        c->finish();
      }
      if (auto o = s.object("optimizer")) {
        parse_optimizer(*o, stage.optimizer);
        report_optimizer_issues(*o, stage.optimizer);
        o->finish();
      }
      if (const Json* list = s.any("scenarios")) {
        parse_stage_scenarios(*list, s.pointer("scenarios"), issues, base_dir, job.plant, stage.scenarios);
      } else {
        issues.add(s.pointer("scenarios"), "is required: the scenarios this stage is scored on");
      }
      if (stage.fault_processor) {
        for (StageScenarioSpec& sc : stage.scenarios) sc.scenario.fault_processor = *stage.fault_processor;
      }
      // Weights that leave every tracked channel unscored would tune against nothing. The
      // message names the stage's weights when it sets them (a deleted or zeroed weight is
      // the usual cause) and the channels its scenarios track.
      bool scored = false;
      bool tracked[simulation::kChannelCount] = {};
      for (const StageScenarioSpec& sc : stage.scenarios) {
        for (int c = 0; c < simulation::kChannelCount; ++c) {
          tracked[c] |= sc.scenario.tracked(static_cast<simulation::Channel>(c));
          scored |= sc.scenario.tracked(static_cast<simulation::Channel>(c)) && stage.cost.weights[c] > 0.0;
        }
      }
      if (!stage.scenarios.empty() && !scored) {
        const Json* stage_cost = s.any("cost");
        const bool own_weights = stage_cost != nullptr && stage_cost->is_object() && stage_cost->contains("weights");
        std::string channels;
        for (int c = 0; c < simulation::kChannelCount; ++c)
          if (tracked[c]) channels += (channels.empty() ? "" : ", ") + std::string(simulation::kChannelNames[c]);
        issues.add(s.pointer("cost") + (own_weights ? "/weights" : ""),
                   "no scenario of this stage tracks a channel with a positive weight (they track " +
                       (channels.empty() ? std::string("none") : channels) + "): the cost would be constant");
      }
      s.finish();
      job.stages.push_back(std::move(stage));
    }
  }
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

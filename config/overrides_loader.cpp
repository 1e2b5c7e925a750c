#include "config/overrides_loader.hpp"

#include <string>

#include "optimizer/enums.hpp"

namespace ladrc::config {
namespace {

// A non-empty list of distinct command-axis names; what is wrong is reported at its element.
std::array<bool, 4> read_smoothness_axes(ObjectReader& r) {
  std::array<bool, 4> axes{};
  const std::string at = r.pointer("smoothness_axes");
  const Json* list = r.array("smoothness_axes");
  if (!list) return {true, true, true, true};
  if (list->empty()) r.issues().add(at, "must name at least one command axis (thrust, roll, pitch, yaw)");
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string element = child_pointer(at, std::to_string(k));
    const Json& name = (*list)[k];
    if (!name.is_string()) {
      r.issues().add(element, "must be the name of a command axis (thrust, roll, pitch, yaw)");
      continue;
    }
    const auto axis = control::from_name(simulation::kCommandAxisNames, name.get<std::string>());
    if (!axis) {
      add_unknown_name(r.issues(), element, "command axis", name.get<std::string>(), simulation::kCommandAxisNames);
      continue;
    }
    bool& counted = axes[static_cast<int>(*axis)];
    if (counted) r.issues().add(element, "names " + name.get<std::string>() + " twice");
    counted = true;
  }
  if (list->empty()) return {true, true, true, true};
  return axes;
}

void parse_cost(ObjectReader& r, objectives::CostSpec& c) {
  c.criterion = r.enumerated("criterion", "criterion", objectives::kCriterionNames, c.criterion);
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
  c.smoothness_weight = r.non_negative("smoothness_weight", c.smoothness_weight);
  if (r.has("smoothness_axes")) c.smoothness_axes = read_smoothness_axes(r);
  c.tilt_weight = r.non_negative("tilt_weight", c.tilt_weight);
  c.divergence_penalty = r.positive("divergence_penalty", c.divergence_penalty);
  add_validation_issues(r.issues(), r.pointer(), c.validate());
}

void parse_ensemble(ObjectReader& r, objectives::EnsembleSpec& e) {
  e.aggregate = r.enumerated("aggregate", "aggregate", objectives::kAggregateNames, e.aggregate);
  e.cvar_alpha = r.positive("cvar_alpha", e.cvar_alpha);
  if (e.cvar_alpha > 1.0)
    r.issues().add(r.pointer("cvar_alpha"), "must be in (0, 1], got " + std::to_string(e.cvar_alpha));
}

void parse_constraints(ObjectReader& r, objectives::StageConstraints& c) {
  c.w0_over_wc_min = r.non_negative("w0_over_wc_min", c.w0_over_wc_min);
  c.inner_over_outer_min = r.non_negative("inner_over_outer_min", c.inner_over_outer_min);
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

// An optional enum-valued key: its value when present and known; an unknown name is
// reported. Like the descent keys, it is marked known only when present (as it always was).
template <typename E>
std::optional<E> read_enum(ObjectReader& r, const char* key, const char* what,
                           std::optional<E> (*parse)(std::string_view), std::vector<std::string> (*names)()) {
  if (!r.has(key)) return std::nullopt;
  const std::string s = r.string(key, "");
  const std::optional<E> v = parse(s);
  if (!v) add_unknown_name(r.issues(), r.pointer(key), what, s, names());
  return v;
}

// The optimizer object is flat: each key names the field of the same name in its section
// (stop, pso, sd, hpso) of OptimizerOptions.
void parse_optimizer(ObjectReader& r, optimizer::OptimizerOptions& o) {
  o.name = r.string("name", o.name);
  auto count = [&r](const char* key, std::size_t fallback, long long min, long long max) {
    return static_cast<std::size_t>(r.integer(key, static_cast<long long>(fallback), min, max));
  };
  o.stop.iterations = count("iterations", o.stop.iterations, 0, 1000000);
  o.stop.budget = count("budget", o.stop.budget, 0, 1000000000);
  if (r.has("target")) o.stop.target = r.number("target", o.stop.target);
  o.stop.stall_iterations = count("stall_iterations", o.stop.stall_iterations, 0, 1000000);
  o.stop.stall_tolerance = r.non_negative("stall_tolerance", o.stop.stall_tolerance);
  o.pso.swarm_size = count("swarm_size", o.pso.swarm_size, 2, 100000);
  o.pso.c1 = r.non_negative("c1", o.pso.c1);
  o.pso.c2 = r.non_negative("c2", o.pso.c2);
  if (auto v = read_enum(r, "inertia", "inertia schedule", optimizer::parse_inertia_schedule,
                         optimizer::inertia_schedule_names))
    o.pso.inertia = *v;
  o.pso.inertia_start = r.non_negative("inertia_start", o.pso.inertia_start);
  o.pso.inertia_end = r.non_negative("inertia_end", o.pso.inertia_end);
  o.pso.velocity_clamp = r.positive("velocity_clamp", o.pso.velocity_clamp);
  if (auto v =
          read_enum(r, "bounds", "bound handling", optimizer::parse_bound_handling, optimizer::bound_handling_names))
    o.pso.bounds = *v;
  if (auto v =
          read_enum(r, "topology", "swarm topology", optimizer::parse_swarm_topology, optimizer::swarm_topology_names))
    o.pso.topology = *v;
  o.pso.neighbours = count("neighbours", o.pso.neighbours, 1, 100000);
  o.pso.growth_start = r.non_negative("growth_start", o.pso.growth_start);
  o.pso.growth_end = r.positive("growth_end", o.pso.growth_end);
  // The descent keys set both descents, hpso's refinement and the `sd` optimiser's, which
  // otherwise keep their own defaults (docs/optimizer.md). Each key is read once.
  auto both = [&o](auto member, auto value) { o.sd.*member = o.hpso.descent.*member = value; };
  using SD = optimizer::SteepestDescentOptions;
  if (r.has("initial_step")) both(&SD::initial_step, r.positive("initial_step", o.sd.initial_step));
  if (r.has("descent_iterations"))
    both(&SD::descent_iterations, count("descent_iterations", o.sd.descent_iterations, 1, 100000));
  if (auto v = read_enum(r, "gradient", "gradient scheme", optimizer::parse_gradient_scheme,
                         optimizer::gradient_scheme_names))
    both(&SD::gradient, *v);
  if (r.has("fd_step")) both(&SD::fd_step, r.positive("fd_step", o.sd.fd_step));
  if (r.has("descent_expansions"))
    both(&SD::descent_expansions, count("descent_expansions", o.sd.descent_expansions, 0, 60));
  o.hpso.resume_descent = r.boolean("resume_descent", o.hpso.resume_descent);
  o.hpso.descent_share = r.positive("descent_share", o.hpso.descent_share);
  o.hpso.carry_step = r.boolean("carry_step", o.hpso.carry_step);
}

// validate() names fields "section.field" after the struct; the field is the job's key. NLopt's
// options come only from the name ("nlopt:<NAME>[+<LOCAL>]"), so their issues point at it.
void report_optimizer_issues(ObjectReader& r, const optimizer::OptimizerOptions& o) {
  for (const optimizer::OptionIssue& issue : o.validate()) {
    const auto dot = issue.field.find('.');
    const std::string section = dot == std::string::npos ? "" : issue.field.substr(0, dot);
    if (issue.field == "name") {
      add_unknown_name(r.issues(), r.pointer("name"), "optimizer", o.name, optimizer::optimizer_names());
      continue;
    }
    const std::string key = section == "nlopt" ? "name" : issue.field.substr(dot + 1);
    r.issues().add(r.pointer(key), issue.rule + ", got " + issue.value);
  }
}

}  // namespace

void parse_overrides(ObjectReader& r, StageSettings& settings) {
  r.read_object("cost", [&](ObjectReader& c) { parse_cost(c, settings.cost); });
  r.read_object("ensemble", [&](ObjectReader& e) { parse_ensemble(e, settings.ensemble); });
  r.read_object("constraints", [&](ObjectReader& c) { parse_constraints(c, settings.constraints); });
  r.read_object("fault_processor", [&](ObjectReader& f) { parse_fault_processor(f, settings.fault_processor); });
  r.read_object("optimizer", [&](ObjectReader& o) {
    parse_optimizer(o, settings.optimizer);
    report_optimizer_issues(o, settings.optimizer);
  });
}

}  // namespace ladrc::config

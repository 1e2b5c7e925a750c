#include "config/stage_loader.hpp"

#include <algorithm>

#include "config/stage_scenarios_loader.hpp"
#include "control/enum_names.hpp"
#include "optimizer/enums.hpp"

namespace ladrc::config {
namespace {

using control::Loop;

void parse_box(const Json& json, const std::string& pointer, JsonIssues& issues, ParameterBox& box) {
  if (!json.is_array() || json.size() != 2) {
    issues.add(pointer, "must be [lower, upper], got " + describe(json));
    return;
  }
  const auto lo = read_number(json[0], child_pointer(pointer, std::size_t{0}), issues);
  const auto hi = read_number(json[1], child_pointer(pointer, std::size_t{1}), issues);
  if (!lo || !hi) return;
  if (!(*lo < *hi)) {
    issues.add(pointer, "inverted or empty bounds: lower " + json[0].dump() + " must be below upper " + json[1].dump());
    return;
  }
  if (*lo <= 0.0) {
    issues.add(child_pointer(pointer, std::size_t{0}),
               "gains must be positive: lower bound " + json[0].dump() + " must be > 0");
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

std::vector<Loop> parse_loops(ObjectReader& s) {
  std::vector<Loop> loops;
  const Json* list = s.array("loops");
  if (!list) {
    if (!s.has("loops")) s.issues().add(s.pointer("loops"), "is required: the loops this stage tunes");
    return loops;
  }
  for (std::size_t k = 0; k < list->size(); ++k) {
    const Json& l = (*list)[k];
    const std::string at = child_pointer(s.pointer("loops"), k);
    if (!l.is_string()) {
      s.issues().add(at, "must be a loop name, got " + describe(l));
      continue;
    }
    const auto loop = control::loop_from_name(l.get<std::string>());
    if (!loop) {
      add_unknown_name(s.issues(), at, "loop", l.get<std::string>(), control::kLoopNames);
      continue;
    }
    if (std::find(loops.begin(), loops.end(), *loop) != loops.end()) {
      s.issues().add(at, "loop \"" + l.get<std::string>() + "\" listed twice");
      continue;
    }
    loops.push_back(*loop);
  }
  if (list->empty()) s.issues().add(s.pointer("loops"), "must list at least one loop");
  return loops;
}

// Each tuned loop's default box under the stage's "scale", then its "bounds" entries: a loop
// may set its own "scale" and any of b0, w0, wc as [lower, upper].
void parse_boxes(ObjectReader& s, const plant::QuadrotorParams& plant, StageSpec& stage) {
  const optimizer::Scaling stage_scale = parse_scale(s, optimizer::Scaling::kLog);
  for (Loop l : stage.loops) stage.boxes[control::loop_index(l)] = default_box(l, plant);
  for (auto& boxes : stage.boxes) {
    for (ParameterBox& b : boxes) b.scaling = stage_scale;
  }
  auto bounds = s.object("bounds");
  if (!bounds) return;
  for (Loop l : control::kAllLoops) {
    auto lb = bounds->object(control::loop_name(l));
    if (!lb) continue;
    if (std::find(stage.loops.begin(), stage.loops.end(), l) == stage.loops.end())
      s.issues().add(lb->pointer(), std::string("loop ") + control::loop_name(l) + " is not tuned by this stage");
    auto& boxes = stage.boxes[control::loop_index(l)];
    const optimizer::Scaling loop_scale = parse_scale(*lb, stage_scale);
    for (const auto& [field, key] : objectives::kGainFieldNames) {
      ParameterBox& box = boxes[static_cast<int>(field)];
      box.scaling = loop_scale;
      if (const Json* v = lb->any(key)) parse_box(*v, lb->pointer(key), s.issues(), box);
    }
    lb->finish();
  }
  bounds->finish();
}

// Weights that leave every tracked channel unscored would tune against nothing. The message
// names the stage's weights when it sets them (a deleted or zeroed weight is the usual cause)
// and the channels its scenarios track.
void check_scored(ObjectReader& s, const StageSpec& stage) {
  bool scored = false;
  bool tracked[simulation::kChannelCount] = {};
  for (const StageScenarioSpec& sc : stage.scenarios) {
    for (int c = 0; c < simulation::kChannelCount; ++c) {
      tracked[c] |= sc.scenario.tracked(static_cast<simulation::Channel>(c));
      scored |= sc.scenario.tracked(static_cast<simulation::Channel>(c)) && stage.cost.weights[c] > 0.0;
    }
  }
  if (stage.scenarios.empty() || scored) return;
  const Json* stage_cost = s.any("cost");
  const bool own_weights = stage_cost != nullptr && stage_cost->is_object() && stage_cost->contains("weights");
  std::string channels;
  for (int c = 0; c < simulation::kChannelCount; ++c)
    if (tracked[c]) channels += (channels.empty() ? "" : ", ") + std::string(simulation::kChannelNames[c]);
  s.issues().add(own_weights ? child_pointer(s.pointer("cost"), "weights") : s.pointer("cost"),
                 "no scenario of this stage tracks a channel with a positive weight (they track " +
                     (channels.empty() ? std::string("none") : channels) + "): the cost would be constant");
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

StageSpec parse_stage(ObjectReader& s, std::size_t index, const StageContext& context) {
  StageSpec stage;
  stage.name = s.string("name", "stage" + std::to_string(index));
  if (!valid_identifier(stage.name))
    s.issues().add(s.pointer("name"), "must be an identifier (letters, digits, _), got \"" + stage.name + "\"");
  for (const StageSpec& earlier : context.earlier) {
    if (earlier.name == stage.name) s.issues().add(s.pointer("name"), "duplicate stage name \"" + stage.name + "\"");
  }
  stage.loops = parse_loops(s);
  parse_boxes(s, context.plant, stage);
  StageSettings settings = context.defaults;
  parse_overrides(s, settings);
  stage.cost = settings.cost;
  stage.ensemble = settings.ensemble;
  stage.constraints = settings.constraints;
  stage.optimizer = settings.optimizer;
  stage.fault_processor = settings.fault_processor;
  if (const Json* list = s.any("scenarios")) {
    parse_stage_scenarios(*list, s.pointer("scenarios"), s.issues(), context.base_dir, context.plant, stage.scenarios,
                          context.inputs);
  } else {
    s.issues().add(s.pointer("scenarios"), "is required: the scenarios this stage is scored on");
  }
  if (stage.fault_processor) {
    for (StageScenarioSpec& sc : stage.scenarios) sc.scenario.fault_processor = *stage.fault_processor;
  }
  check_scored(s, stage);
  s.finish();
  return stage;
}

}  // namespace ladrc::config

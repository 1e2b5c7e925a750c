#include "config/scenario_loader.hpp"

#include "config/job_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "config/input_error.hpp"
#include "config/job_files.hpp"

namespace ladrc::config {
namespace {

using simulation::Channel;
using simulation::kChannelCount;
using simulation::kChannelNames;
using simulation::ReferenceSignal;

std::vector<std::string> names(const char* const* list, int count) { return {list, list + count}; }

int state_index(const std::string& name) {
  for (int i = 0; i < plant::kStateSize; ++i) {
    if (name == plant::kStateNames[i]) return i;
  }
  return -1;
}

simulation::ReferenceSignal parse_reference(const Json& json, const std::string& pointer, JsonIssues& issues,
                                            double hold) {
  simulation::ReferenceSignal ref;
  ref.initial = hold;
  if (json.is_number()) {  // shorthand: a constant reference
    ref.initial = read_number(json, pointer, issues).value_or(hold);
    return ref;
  }
  ObjectReader r(json, pointer, issues);
  if (!r.valid()) return ref;
  ref.initial = r.number("initial", hold);
  if (const Json* steps = r.array("steps")) {
    for (std::size_t i = 0; i < steps->size(); ++i) {
      ObjectReader s((*steps)[i], child_pointer(r.pointer("steps"), i), issues);
      if (!s.valid()) continue;
      simulation::LevelStep step;
      step.time = s.non_negative("t", 0.0);
      step.value = s.number("value", 0.0);
      if (!s.has("t")) issues.add(s.pointer("t"), "is required (the step time in seconds)");
      if (!s.has("value")) issues.add(s.pointer("value"), "is required (the level from t on)");
      s.finish();
      if (!ref.steps.empty() && step.time < ref.steps.back().time)
        issues.add(s.pointer("t"), "steps must be in time order");
      ref.steps.push_back(step);
    }
  }
  if (auto w = r.object("rectangular")) {
    ref.has_wave = true;
    ref.wave.start = w->non_negative("start", 0.0);
    ref.wave.amplitude = w->number("amplitude", 0.0);
    ref.wave.period = w->positive("period", 1.0);
    ref.wave.duty = w->positive("duty", 0.5);
    if (ref.wave.duty >= 1.0) issues.add(w->pointer("duty"), "must be in (0, 1), got " + std::to_string(ref.wave.duty));
    ref.wave.cycles = static_cast<int>(w->integer("cycles", 0, 0, 1000000));
    if (!w->has("period")) issues.add(w->pointer("period"), "is required (seconds)");
    w->finish();
  }
  if (auto s = r.object("sine")) {
    ref.has_sine = true;
    ref.sine.amplitude = s->number("amplitude", 0.0);
    ref.sine.omega = s->non_negative("omega", 0.0);
    ref.sine.phase = s->number("phase", 0.0);
    s->finish();
  }
  r.finish();
  return ref;
}

// How scenario files name a disturbance's channel and kind (docs/scenarios.md).
constexpr control::EnumNames<plant::DisturbanceChannel, 6> kDisturbanceChannelNames{
    {{plant::DisturbanceChannel::kRoll, "roll"},
     {plant::DisturbanceChannel::kPitch, "pitch"},
     {plant::DisturbanceChannel::kYaw, "yaw"},
     {plant::DisturbanceChannel::kX, "x"},
     {plant::DisturbanceChannel::kY, "y"},
     {plant::DisturbanceChannel::kZ, "z"}}};
constexpr control::EnumNames<plant::DisturbanceKind, 4> kDisturbanceKindNames{
    {{plant::DisturbanceKind::kConstant, "constant"},
     {plant::DisturbanceKind::kStep, "step"},
     {plant::DisturbanceKind::kPulse, "pulse"},
     {plant::DisturbanceKind::kSine, "sine"}}};

// A required key naming a `what` of `table`: its value, or nullopt once reported missing or
// unknown (with the table's names as the accepted ones).
template <typename E, std::size_t N>
std::optional<E> required_enum(ObjectReader& r, const char* key, const char* what,
                               const control::EnumNames<E, N>& table) {
  const std::string name = r.string(key, "");
  if (const auto value = control::from_name(table, name)) return value;
  if (r.has(key)) {
    add_unknown_name(r.issues(), r.pointer(key), what, name, table);
  } else {
    std::string accepted;
    for (const control::EnumName<E>& entry : table) accepted += std::string(" ") + entry.name;
    r.issues().add(r.pointer(key), "is required: one of" + accepted);
  }
  return std::nullopt;
}

}  // namespace

plant::QuadrotorParams parse_plant_params(ObjectReader& r, plant::QuadrotorParams p) {
  p.mass = r.positive("mass", p.mass);
  p.gravity = r.positive("gravity", p.gravity);
  p.arm_length = r.positive("arm_length", p.arm_length);
  p.thrust_coeff = r.positive("thrust_coeff", p.thrust_coeff);
  p.torque_coeff = r.positive("torque_coeff", p.torque_coeff);
  p.inertia_x = r.positive("inertia_x", p.inertia_x);
  p.inertia_y = r.positive("inertia_y", p.inertia_y);
  p.inertia_z = r.positive("inertia_z", p.inertia_z);
  p.rotor_inertia = r.non_negative("rotor_inertia", p.rotor_inertia);
  p.sample_time = r.positive("sample_time", p.sample_time);
  p.rotor_speed_max = r.non_negative("rotor_speed_max", p.rotor_speed_max);
  p.substeps = static_cast<int>(r.integer("substeps", p.substeps, 1, 1000));
  p.motor_time_constant = r.non_negative("motor_time_constant", p.motor_time_constant);
  p.rotor_accel_max = r.non_negative("rotor_accel_max", p.rotor_accel_max);
  p.measurement_delay =
      static_cast<int>(r.integer("measurement_delay", p.measurement_delay, 0, plant::kMaxMeasurementDelay));
  p.rotor_speed_min = r.non_negative("rotor_speed_min", p.rotor_speed_min);
  add_validation_issues(r.issues(), r.pointer(), p.validate());
  return p;
}

simulation::Scenario parse_scenario(const Json& json, const std::string& pointer, JsonIssues& issues,
                                    const std::string& default_name) {
  simulation::Scenario s;
  ObjectReader r(json, pointer, issues);
  if (!r.valid()) return s;
  s.name = r.string("name", default_name);
  s.description = r.string("description", "");
  s.duration = r.positive("duration", s.duration);
  if (s.duration > 3600.0)
    issues.add(r.pointer("duration"), "must be at most 3600 s, got " + std::to_string(s.duration));

  if (auto init = r.object("initial_state")) {
    for (int i = 0; i < plant::kStateSize; ++i) s.initial_state[i] = init->number(plant::kStateNames[i], 0.0);
    init->finish();
  }
  const std::string mode = r.string("mode", "position");
  if (mode == "attitude")
    s.attitude_mode = true;
  else if (mode != "position")
    add_unknown_name(issues, r.pointer("mode"), "mode", mode, {"position", "attitude"});

  // Each channel holds its initial value unless told otherwise.
  for (int c = 0; c < simulation::kChannelCount; ++c)
    s.references[c].initial = s.initial_state[simulation::kChannelState[c]];
  if (auto refs = r.object("references")) {
    for (int c = 0; c < simulation::kChannelCount; ++c) {
      if (const Json* ref = refs->any(simulation::kChannelNames[c])) {
        s.references[c] = parse_reference(*ref, refs->pointer(simulation::kChannelNames[c]), issues,
                                          s.initial_state[simulation::kChannelState[c]]);
      }
    }
    if (!s.attitude_mode) {
      for (simulation::Channel c : {simulation::Channel::kPhi, simulation::Channel::kTheta}) {
        if (refs->has(simulation::kChannelNames[static_cast<int>(c)]))
          issues.add(
              refs->pointer(simulation::kChannelNames[static_cast<int>(c)]),
              "phi and theta references need \"mode\": \"attitude\" (in position mode the x and y loops set them)");
      }
    } else {
      for (simulation::Channel c : {simulation::Channel::kX, simulation::Channel::kY}) {
        if (refs->has(simulation::kChannelNames[static_cast<int>(c)]))
          issues.add(refs->pointer(simulation::kChannelNames[static_cast<int>(c)]),
                     "x and y references are not flown in \"mode\": \"attitude\"");
      }
    }
    refs->finish();
  }

  if (auto noise = r.object("noise")) {
    s.noise.level = noise->non_negative("level", 0.0);
    if (s.noise.level > 1.0)
      issues.add(noise->pointer("level"), "must be in [0, 1] (0.05 is 5 %), got " + std::to_string(s.noise.level));
    s.noise.seed = static_cast<std::uint64_t>(noise->integer("seed", 1, 0, (1LL << 53)));
    if (const Json* signals = noise->array("signals")) {
      s.noise.applies.fill(false);
      for (std::size_t i = 0; i < signals->size(); ++i) {
        const Json& v = (*signals)[i];
        const std::string at = child_pointer(noise->pointer("signals"), i);
        const int idx = v.is_string() ? state_index(v.get<std::string>()) : -1;
        if (!v.is_string())
          issues.add(at, "must be a state name, got " + describe(v));
        else if (idx < 0)
          add_unknown_name(issues, at, "signal", v.get<std::string>(), names(plant::kStateNames, plant::kStateSize));
        else
          s.noise.applies[idx] = true;
      }
    }
    if (auto scale = noise->object("scale")) {
      for (int i = 0; i < plant::kStateSize; ++i) s.noise.scale[i] = scale->positive(plant::kStateNames[i], 0.0);
      scale->finish();
    }
    noise->finish();
  }

  if (const Json* list = r.array("disturbances")) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      ObjectReader d((*list)[i], child_pointer(r.pointer("disturbances"), i), issues);
      if (!d.valid()) continue;
      plant::DisturbanceComponent c;
      const auto channel = required_enum(d, "channel", "disturbance channel", kDisturbanceChannelNames);
      const auto kind = required_enum(d, "kind", "disturbance kind", kDisturbanceKindNames);
      const bool ok = channel && kind;
      if (channel) c.channel = *channel;
      if (kind) c.kind = *kind;
      c.amplitude = d.number("amplitude", 0.0);
      c.start = d.non_negative("start", 0.0);
      c.duration = d.positive("duration", 0.0);
      c.omega = d.non_negative("omega", 0.0);
      c.phase = d.number("phase", 0.0);
      if (c.kind == plant::DisturbanceKind::kPulse && !d.has("duration"))
        issues.add(d.pointer("duration"), "is required for a pulse (seconds)");
      d.finish();
      if (!ok) continue;
      if (s.disturbances.size() >= plant::Disturbances::kCapacity) {
        issues.add(d.pointer(),
                   "too many disturbance components (at most " + std::to_string(plant::Disturbances::kCapacity) + ")");
        continue;
      }
      s.disturbances.add(c);
    }
  }

  if (const Json* list = r.array("faults")) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      ObjectReader f((*list)[i], child_pointer(r.pointer("faults"), i), issues);
      if (!f.valid()) continue;
      plant::RotorFault fault;
      fault.rotor = static_cast<int>(f.integer("rotor", 1, 1, 4));
      fault.alpha = f.non_negative("alpha", 1.0);
      if (fault.alpha > 1.0)
        issues.add(f.pointer("alpha"), "must be in [0, 1] (0.8 = 20 % loss), got " + std::to_string(fault.alpha));
      fault.start = f.non_negative("start", 0.0);
      if (!f.has("rotor")) issues.add(f.pointer("rotor"), "is required (1..4)");
      if (!f.has("alpha")) issues.add(f.pointer("alpha"), "is required (effectiveness, 0..1)");
      f.finish();
      if (s.faults.size() >= plant::RotorFaultSchedule::kCapacity) {
        issues.add(f.pointer(),
                   "too many fault events (at most " + std::to_string(plant::RotorFaultSchedule::kCapacity) + ")");
        continue;
      }
      s.faults.add(fault);
    }
  }

  if (auto v = r.object("plant_variation")) {
    s.variation.mass_scale = v->positive("mass_scale", 1.0);
    s.variation.inertia_scale = v->positive("inertia_scale", 1.0);
    v->finish();
  }
  if (auto g = r.object("divergence")) {
    s.guard.max_tilt = g->positive("max_tilt", s.guard.max_tilt);
    s.guard.ground_z = g->number("ground_z", s.guard.ground_z);
    s.guard.max_position_error = g->positive("max_position_error", s.guard.max_position_error);
    s.guard.max_speed = g->positive("max_speed", s.guard.max_speed);
    s.guard.max_rate = g->positive("max_rate", s.guard.max_rate);
    g->finish();
  }
  if (auto m = r.object("metrics")) {
    s.metrics.settling_band = m->positive("settling_band", s.metrics.settling_band);
    s.metrics.rise_low = m->non_negative("rise_low", s.metrics.rise_low);
    s.metrics.rise_high = m->positive("rise_high", s.metrics.rise_high);
    m->finish();
  }
  if (auto fp = r.object("fault_processor")) {
    s.fault_processor.enabled = fp->boolean("enabled", s.fault_processor.enabled);
    s.fault_processor.filter_tau = fp->non_negative("filter_tau", s.fault_processor.filter_tau);
    if (s.fault_processor.filter_tau > 10.0)
      issues.add(fp->pointer("filter_tau"),
                 "must be a time in [0, 10] s (0: unfiltered), got " + std::to_string(s.fault_processor.filter_tau));
    fp->finish();
  }
  r.mark_known("plant");  // read by load_scenario, which owns the nominal model
  r.finish();

  // Cross-field rules the readers cannot see (ordering, consistency), named by field.
  if (issues.empty()) add_validation_issues(issues, pointer, s.validate());
  return s;
}

void check_control_periods(const simulation::Scenario& s, const plant::QuadrotorParams& p, const std::string& pointer,
                           JsonIssues& issues) {
  if (!(s.duration > 0.0) || !(p.sample_time > 0.0)) return;  // already reported
  // prepare_scenario stores a reference per period and the noise table a sample per state
  // and period: a tiny sample_time over a long duration would ask for terabytes (and the
  // period count would not fit an int) instead of failing with a message.
  const double periods = std::round(s.duration / p.sample_time);
  if (periods < 1.0 || periods > static_cast<double>(kMaxControlPeriods)) {
    std::ostringstream m;
    m << "flies round(duration / sample_time) = round(" << s.duration << " / " << p.sample_time << ") = " << periods
      << " control periods; must be in [1, " << kMaxControlPeriods << "]";
    issues.add(child_pointer(pointer, "duration"), m.str());
  }
  // The step events of every channel are listed (and tracked by the metrics) per flight.
  double events = 0.0;
  for (int c = 0; c < simulation::kChannelCount; ++c) {
    const simulation::ReferenceSignal& ref = s.references[c];
    const double channel = ref.event_count_bound(s.duration);
    events += channel;
    if (channel > static_cast<double>(kMaxReferenceEvents)) {
      const std::string at = child_pointer(child_pointer(pointer, "references"), simulation::kChannelNames[c]);
      std::ostringstream m;
      m << "has " << channel << " level changes in " << s.duration << " s; at most " << kMaxReferenceEvents
        << " per flight";
      if (ref.has_wave) m << " (a longer rectangular period, or fewer cycles)";
      issues.add(ref.has_wave ? child_pointer(child_pointer(at, "rectangular"), "period") : child_pointer(at, "steps"),
                 m.str());
      return;
    }
  }
  if (events > static_cast<double>(kMaxReferenceEvents)) {
    std::ostringstream m;
    m << "have " << events << " level changes in all; at most " << kMaxReferenceEvents << " per flight";
    issues.add(child_pointer(pointer, "references"), m.str());
  }
}

LoadedScenario load_scenario_text(const std::string& text, const std::string& source,
                                  const plant::QuadrotorParams& airframe) {
  return load_scenario_json(parse_json_text(text, source), source, std::filesystem::path(source).stem().string(),
                            airframe);
}

LoadedScenario load_scenario_json(const Json& json, const std::string& source, const std::string& stem,
                                  const plant::QuadrotorParams& airframe) {
  JsonIssues issues(source);
  LoadedScenario loaded;
  loaded.plant = airframe;
  loaded.scenario = parse_scenario(json, "", issues, stem);
  if (json.is_object() && json.contains("plant")) {
    ObjectReader plant_reader(json["plant"], "/plant", issues);
    if (plant_reader.valid()) {
      loaded.plant = parse_plant_params(plant_reader, loaded.plant);
      plant_reader.finish();
    }
  }
  if (issues.empty()) check_control_periods(loaded.scenario, loaded.plant, "", issues);
  issues.throw_if_any();
  return loaded;
}

LoadedScenario load_scenario(const std::string& path, const plant::QuadrotorParams& airframe) {
  require_utf8_path(path, "scenario file");  // its stem names the scenario in outputs
  return load_scenario_text(read_text_file(path), path, airframe);
}

}  // namespace ladrc::config

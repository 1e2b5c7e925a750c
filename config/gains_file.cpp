#include "config/gains_file.hpp"

#include "config/embedded_hand_picked_gains.hpp"
#include "config/input_error.hpp"
#include "config/scenario_loader.hpp"

namespace ladrc::config {
namespace {

// Calls read(loop, key, pointer, value) for each key of `object` (the value `loops` reads) that
// names a loop, reports every other key as an unknown loop, then finishes `loops`.
template <typename Read>
void for_each_loop_entry(ObjectReader& loops, const Json& object, Read read) {
  for (const auto& [key, value] : object.items()) {
    const std::string at = loops.pointer(key);
    loops.mark_known(key.c_str());
    if (const auto loop = control::loop_from_name(key))
      read(*loop, key, at, value);
    else
      add_unknown_name(loops.issues(), at, "loop", key, control::kLoopNames);
  }
  loops.finish();
}

}  // namespace

GainsFile parse_gains(const Json& json, const std::string& source) {
  JsonIssues issues(source);
  GainsFile g;
  g.source = source;
  ObjectReader r(json, "", issues);
  if (r.valid()) {
    const std::string format = r.string("format", "");
    if (format != "ladrc-gains")
      issues.add("/format",
                 "must be \"ladrc-gains\", got " + (r.has("format") ? json["format"].dump() : std::string("nothing")));
    const long long version = r.integer("version", 0, 0, 1000000);
    if (r.has("version") && version != 1)
      issues.add("/version", "unsupported version " + std::to_string(version) + "; this tool reads version 1");
    if (!r.has("version")) issues.add("/version", "is required (1)");
    // "controllers": the tuned loops; "fixed": the loops a tuning job held fixed. Both
    // are gains the file's producer flew with.
    auto read_loops = [&](const char* section) {
      auto loops = r.object(section);
      if (!loops) return false;
      for_each_loop_entry(*loops, json[section],
                          [&](control::Loop loop, const std::string& key, const std::string& at, const Json& value) {
                            if (g.has_ladrc[control::loop_index(loop)]) {
                              issues.add(at, "loop " + key + " appears in both \"controllers\" and \"fixed\"");
                              return;
                            }
                            ObjectReader c(value, at, issues);
                            if (!c.valid()) return;
                            const int order = static_cast<int>(c.integer("order", control::loop_order(loop), 1, 2));
                            if (order != control::loop_order(loop))
                              issues.add(c.pointer("order"), "loop " + key + " is of order " +
                                                                 std::to_string(control::loop_order(loop)) + ", got " +
                                                                 std::to_string(order));
                            control::LadrcGains<double>& gains = g.ladrc[control::loop_index(loop)];
                            gains.b0 = c.positive("b0", 0.0);
                            gains.w0 = c.positive("w0", 0.0);
                            gains.wc = c.positive("wc", 0.0);
                            for (const char* k : {"b0", "w0", "wc"}) {
                              if (!c.has(k)) issues.add(c.pointer(k), "is required (a positive number)");
                            }
                            // Informational: the stage that tuned the loop. Never read, but it must be what tune
                            // writes, so that a hand edit that broke it is not passed on as if it were intact.
                            if (const Json* cascade = c.any("cascade"); cascade != nullptr && !cascade->is_string())
                              issues.add(c.pointer("cascade"),
                                         "must be a string (the stage that tuned the loop), got " + describe(*cascade));
                            c.finish();
                            g.has_ladrc[control::loop_index(loop)] = true;
                          });
      return true;
    };
    if (!read_loops("controllers") && !r.has("controllers"))
      issues.add("/controllers", "is required (an object of loops)");
    read_loops("fixed");
    if (auto pid = r.object("pid")) {
      for_each_loop_entry(*pid, json["pid"],
                          [&](control::Loop loop, const std::string&, const std::string& at, const Json& value) {
                            ObjectReader c(value, at, issues);
                            if (!c.valid()) return;
                            control::PidGains<double>& gains = g.pid[control::loop_index(loop)];
                            gains.kp = c.non_negative("kp", 0.0);
                            gains.ki = c.non_negative("ki", 0.0);
                            gains.kd = c.non_negative("kd", 0.0);
                            c.finish();
                            g.has_pid[control::loop_index(loop)] = true;
                          });
    }
    // What tune recorded about the run: shown (report, simulate), never read into gains, so
    // their contents are free; each must still have the type tune writes, like every other key.
    for (const char* informational : {"provenance", "cost", "optimizer", "job"}) {
      const Json* v = r.any(informational);
      if (v != nullptr && !v->is_object())
        issues.add(r.pointer(informational), "must be an object (what tune recorded), got " + describe(*v));
    }
    if (const Json* p = r.any("provenance")) g.provenance = *p;
    // Read exactly as a job's plant block (it was written to be pasted as one), so a bad
    // value is refused at its key: a gains file must not fly an airframe it does not state.
    if (auto airframe = r.object("airframe")) {
      g.airframe = parse_plant_params(*airframe, plant::QuadrotorParams{});
      airframe->finish();
    }
    if (const Json* d = r.any("description"); d != nullptr && !d->is_string())
      issues.add(r.pointer("description"), "must be a string, got " + describe(*d));
    r.mark_known("table");
    r.finish();
  }
  issues.throw_if_any();
  return g;
}

GainsFile load_gains_file(const std::string& path) { return parse_gains(read_json_file(path), path); }

const GainsFile& hand_picked_gains() {
  static const GainsFile gains = [] {
    GainsFile g = parse_gains(Json::parse(embedded::hand_picked_gains), "built-in configs/gains/hand_picked.json");
    for (control::Loop l : control::kAllLoops) {
      if (!g.has_ladrc[control::loop_index(l)] || !g.has_pid[control::loop_index(l)])
        throw std::logic_error(std::string("built-in hand-picked gains lack loop ") + control::loop_name(l));
    }
    return g;
  }();
  return gains;
}

GainsFile overlay(const GainsFile& base, const GainsFile& over) {
  GainsFile out = base;
  for (int i = 0; i < control::kLoopCount; ++i) {
    if (over.has_ladrc[i]) {
      out.ladrc[i] = over.ladrc[i];
      out.has_ladrc[i] = true;
    }
    if (over.has_pid[i]) {
      out.pid[i] = over.pid[i];
      out.has_pid[i] = true;
    }
  }
  out.airframe = over.airframe;
  out.provenance = over.provenance;
  out.source = over.source;
  return out;
}

}  // namespace ladrc::config

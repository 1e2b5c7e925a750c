#include "config/airframe_file.hpp"

#include <filesystem>
#include <optional>

#include "config/input_error.hpp"
#include "config/input_file.hpp"
#include "config/plant_keys.hpp"
#include "config/scenario_loader.hpp"

namespace ladrc::config {
namespace {

constexpr const char* kAirframeInfoKeys[] = {"name", "description", "sources"};

// The file named at `pointer` as an airframe, its problems added there ("in FILE: /mass: ...").
std::optional<plant::QuadrotorParams> read_named_airframe(const std::string& file, const std::string& pointer,
                                                          JsonIssues& issues, const std::string& base_dir,
                                                          std::vector<InputFile>& inputs,
                                                          std::string& airframe_source) {
  if (file.empty()) {
    issues.add(pointer, "must name an airframe file (relative to the job), got \"\"");
    return std::nullopt;
  }
  std::optional<JobFile> text;
  try {
    text = read_job_file(file, base_dir);
  } catch (const InputError& e) {
    issues.add(pointer, e.what());
    return std::nullopt;
  }
  if (!text) {
    issues.add(pointer,
               "airframe file \"" + file + "\" not found" +
                   (base_dir.empty() ? std::string(" among the built-in configs") : " (relative to " + base_dir + ")"));
    return std::nullopt;
  }
  Json json;
  try {
    json = parse_json_text(text->text, file);
  } catch (const InputError& e) {
    issues.add(pointer, std::string("airframe file is not valid JSON: ") + e.what());
    return std::nullopt;
  }
  JsonIssues own(file);
  const AirframeFile airframe = parse_airframe(json, own, std::filesystem::path(file).stem().string());
  for (const std::string& m : own.messages()) issues.add(pointer, "in " + file + ": " + m);
  inputs.push_back({text->path, fnv1a64(text->text)});
  airframe_source = text->path;
  if (!own.empty()) return std::nullopt;
  return airframe.plant;
}

}  // namespace

AirframeFile parse_airframe(const Json& json, JsonIssues& issues, const std::string& default_name) {
  AirframeFile out;
  ObjectReader r(json, "", issues);
  if (!r.valid()) return out;
  out.name = r.string("name", default_name);
  out.description = r.string("description", "");
  if (const Json* sources = r.any("sources")) {
    if (!sources->is_object()) {
      issues.add(r.pointer("sources"),
                 "must be an object mapping a plant key to its source, got " + describe(*sources));
    } else {
      for (const auto& [key, citation] : sources->items()) {
        if (!citation.is_string())
          issues.add(child_pointer(r.pointer("sources"), key),
                     "must be a string (where the value comes from), got " + describe(citation));
      }
    }
  }
  out.plant = parse_plant_params(r, out.plant);
  r.finish();
  return out;
}

AirframeFile load_airframe_file(const std::string& path) {
  const Json json = read_json_file(path);
  JsonIssues issues(path);
  AirframeFile airframe = parse_airframe(json, issues, std::filesystem::path(path).stem().string());
  issues.throw_if_any();
  return airframe;
}

bool looks_like_airframe(const Json& json) {
  if (!json.is_object() || json.contains("stages")) return false;
  bool any_plant_key = false;
  for (const auto& [key, value] : json.items()) {
    if (is_plant_key(key)) {
      any_plant_key = true;
      continue;
    }
    bool info = false;
    for (const char* k : kAirframeInfoKeys) info |= key == k;
    if (!info) return false;
  }
  return any_plant_key;
}

plant::QuadrotorParams parse_job_plant(const Json& value, const std::string& pointer, JsonIssues& issues,
                                       const std::string& base_dir, std::vector<InputFile>& inputs,
                                       std::string& airframe_source) {
  plant::QuadrotorParams table1;
  if (value.is_string())
    return read_named_airframe(value.get<std::string>(), pointer, issues, base_dir, inputs, airframe_source)
        .value_or(table1);
  if (!value.is_object()) {
    issues.add(pointer, "must be an object of plant keys or an airframe file path (\"airframes/NAME.json\"), got " +
                            describe(value));
    return table1;
  }
  ObjectReader r(value, pointer, issues);
  plant::QuadrotorParams base = table1;
  if (const Json* file = r.any("airframe")) {
    if (!file->is_string()) {
      issues.add(r.pointer("airframe"), "must be an airframe file path (relative to the job), got " + describe(*file));
    } else if (auto read = read_named_airframe(file->get<std::string>(), r.pointer("airframe"), issues, base_dir,
                                               inputs, airframe_source)) {
      base = *read;
    }
  }
  const plant::QuadrotorParams plant = parse_plant_params(r, base);
  r.finish();
  return plant;
}

}  // namespace ladrc::config

#pragma once
// Airframe files (configs/airframes/NAME.json, docs/jobs.md "Plant"): one JSON object with a
// "name", a "description", optional "sources" (plant key -> citation, checked to be strings
// and otherwise ignored) and the plant keys at top level. A job's "plant" names one as a
// string, or as {"airframe": PATH, ...keys} whose own keys override the file's.
//
// Precedence of every flight's plant, key by key: a scenario's own plant keys > the job's
// plant keys > the airframe file > the paper's Table 1 (plant/quadrotor_params.hpp).

#include <string>
#include <vector>

#include "config/job_files.hpp"
#include "config/json_reader.hpp"
#include "plant/quadrotor_params.hpp"

namespace ladrc::config {

struct AirframeFile {
  std::string name;
  std::string description;
  plant::QuadrotorParams plant;  // the file's keys over Table 1
};

// The airframe in `json`; its problems go to `issues` (which names the file), pointers from
// the file's root.
AirframeFile parse_airframe(const Json& json, JsonIssues& issues, const std::string& default_name);
// Throws InputError naming the file and every bad key (`ladrc-tune validate AIRFRAME.json`).
AirframeFile load_airframe_file(const std::string& path);
// True for an object without "stages" whose keys are all an airframe file's, at least one of
// them a plant key: what validate reads as an airframe rather than as a job.
bool looks_like_airframe(const Json& json);

// A job's "plant" value at `pointer` in any of its three forms, read over Table 1; a named
// file is read as the job's other files are (config/job_files.hpp: relative to `base_dir`, or
// embedded) and appended to `inputs`, so that a resume refuses a changed airframe.
// `airframe_source` receives the file's path as read, or stays empty.
plant::QuadrotorParams parse_job_plant(const Json& value, const std::string& pointer, JsonIssues& issues,
                                       const std::string& base_dir, std::vector<InputFile>& inputs,
                                       std::string& airframe_source);

}  // namespace ladrc::config

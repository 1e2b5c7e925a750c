#include "tuning/checkpoint.hpp"

#include <algorithm>

#include "config/input_error.hpp"
#include "config/input_file.hpp"
#include "config/job_files.hpp"
#include "output/atomic_file.hpp"
#include "output/version.hpp"

namespace ladrc::tuning {
namespace {

// The checksum covers the document without its "checksum" key, printed as dump() prints it
// (keys sorted, no whitespace), so re-indenting the file by hand does not change it.
std::string checksum_of(config::Json document) {
  document.erase("checksum");
  return config::hash_hex(config::fnv1a64(document.dump()));
}

std::string tool_identity() { return std::string(output::kToolVersion) + " (build " + output::kBuildId + ")"; }

const config::Json& member(const config::Json& j, const char* key, bool (config::Json::*is)() const noexcept,
                           const char* type, const std::string& path) {
  if (!j.is_object() || !j.contains(key) || !(j[key].*is)())
    throw config::InputError(path + ": damaged checkpoint: /" + std::string(key) + " must be " + type);
  return j[key];
}

}  // namespace

void Checkpoint::save(const std::string& dir, bool sync) const {
  config::Json stages = config::Json::array();
  for (const auto& batches : stage_batches) stages.push_back(batches_to_json(batches));
  config::Json files = config::Json::array();
  for (const config::InputFile& f : inputs) files.push_back({{"path", f.path}, {"fnv1a64", config::hash_hex(f.hash)}});
  config::Json j = {{"format", "ladrc-checkpoint"},
                    {"version", kVersion},
                    {"complete", complete},
                    {"job_source", job_source},
                    {"tool_version", tool_identity()},
                    {"job_base_dir", job_base_dir},
                    {"only_stage", only_stage},
                    {"job_text", job_text},
                    {"inputs", files},
                    {"stage_batches", stages}};
  j["checksum"] = checksum_of(j);
  output::write_file_atomically(path_in(dir), j.dump() + "\n", sync);
}

Checkpoint Checkpoint::load(const std::string& dir) {
  const std::string path = path_in(dir);
  const config::Json j = config::read_json_file(path);
  if (!j.is_object() || !j.contains("format") || j["format"] != "ladrc-checkpoint")
    throw config::InputError(path + ": not a ladrc-tune checkpoint (no \"format\": \"ladrc-checkpoint\")");
  const config::Json& version = member(j, "version", &config::Json::is_number_unsigned, "an integer", path);
  if (version != kVersion) {
    const std::string v = version.dump();
    throw config::InputError(
        path + ": checkpoint version " + v + "; this ladrc-tune reads version " + std::to_string(kVersion) +
        (version < kVersion ? " only: a version " + v +
                                  " checkpoint records no hashes of its inputs, so nothing tells whether they changed "
                                  "since; start the run afresh"
                            : ": written by a newer ladrc-tune"));
  }
  const config::Json& checksum = member(j, "checksum", &config::Json::is_string, "a string", path);
  if (checksum.get<std::string>() != checksum_of(j))
    throw config::InputError(path +
                             ": its content does not match its checksum: the checkpoint was edited or damaged since "
                             "ladrc-tune wrote it, and resuming would replay costs no run computed; start the run "
                             "afresh");
  // Another build of the tool may fly a batch differently: replaying its logged costs would
  // then finish with gains neither build would return. (Checkpoints of version 2 written
  // before this key existed carry none and are taken as this build's.)
  if (j.contains("tool_version")) {
    const std::string tool = member(j, "tool_version", &config::Json::is_string, "a string", path).get<std::string>();
    if (tool != tool_identity())
      throw config::InputError(path + ": written by ladrc-tune " + tool + ", this is ladrc-tune " + tool_identity() +
                               ": the logged costs were flown by other code, so a resume could finish with gains "
                               "neither version returns; resume with that version or start the run afresh");
  }
  Checkpoint c;
  c.complete = member(j, "complete", &config::Json::is_boolean, "true or false", path).get<bool>();
  c.job_source = member(j, "job_source", &config::Json::is_string, "a string", path).get<std::string>();
  c.job_base_dir = member(j, "job_base_dir", &config::Json::is_string, "a string", path).get<std::string>();
  c.only_stage = member(j, "only_stage", &config::Json::is_string, "a string", path).get<std::string>();
  c.job_text = member(j, "job_text", &config::Json::is_string, "a string", path).get<std::string>();
  try {
    for (const config::Json& f : member(j, "inputs", &config::Json::is_array, "an array", path)) {
      const std::string hash = f.at("fnv1a64").get<std::string>();
      const std::string file = f.at("path").get<std::string>();
      if (hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw config::InputError(path + ": damaged checkpoint: input " + file + " has no 16-digit hash");
      c.inputs.push_back({file, std::stoull(hash, nullptr, 16)});
    }
    for (const config::Json& stage : member(j, "stage_batches", &config::Json::is_array, "an array", path))
      c.stage_batches.push_back(batches_from_json(stage));
  } catch (const config::Json::exception& e) {
    throw config::InputError(path + ": damaged checkpoint: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw config::InputError(path + ": damaged checkpoint: " + e.what());
  }
  return c;
}

namespace {
const char* const kStartAfresh = "; resuming would mix the run's inputs with today's: restore it, or start a fresh run";
}

void Checkpoint::check_inputs(const std::string& dir) const {
  const std::string path = path_in(dir);
  for (const config::InputFile& f : inputs) {
    const std::optional<std::string> now = config::read_recorded_input(f.path);
    if (!now)
      throw config::InputError(f.path + ": is gone since the checkpoint " + path + " was written" + kStartAfresh);
    if (config::fnv1a64(*now) != f.hash)
      throw config::InputError(f.path + ": changed since the checkpoint " + path + " was written" + kStartAfresh);
  }
}

void Checkpoint::check_job(const config::Job& job, const std::string& dir) const {
  const std::string path = path_in(dir), fresh = kStartAfresh;
  // The job as parsed now reads the files it read then, and nothing else.
  for (const config::InputFile& f : job.inputs) {
    const bool recorded = std::any_of(inputs.begin(), inputs.end(),
                                      [&](const config::InputFile& r) { return r.path == f.path && r.hash == f.hash; });
    if (!recorded)
      throw config::InputError(f.path + ": read by the job but not recorded in the checkpoint " + path + fresh);
  }
  if (stage_batches.size() > job.stages.size())
    throw config::InputError(path + ": damaged checkpoint: logs for " + std::to_string(stage_batches.size()) +
                             " stages, the job has " + std::to_string(job.stages.size()));
}

CheckpointWriter::CheckpointWriter(const Checkpoint& checkpoint, std::string dir, int every)
    : checkpoint_(checkpoint),
      dir_(std::move(dir)),
      every_(static_cast<std::size_t>(every > 0 ? every : 1)),
      last_save_(std::chrono::steady_clock::now()) {}

void CheckpointWriter::save() {
  if (!dir_.empty()) checkpoint_.save(dir_);
  last_save_ = std::chrono::steady_clock::now();
}

void CheckpointWriter::after_live_batch(std::size_t live_batches) {
  if (live_batches % every_ == 0 && std::chrono::steady_clock::now() - last_save_ >= std::chrono::seconds(1)) save();
}

}  // namespace ladrc::tuning

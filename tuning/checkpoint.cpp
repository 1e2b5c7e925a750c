#include "tuning/checkpoint.hpp"

#include "config/input_error.hpp"
#include "output/atomic_file.hpp"

namespace ladrc::tuning {

void Checkpoint::save(const std::string& dir, bool sync) const {
  config::Json stages = config::Json::array();
  for (const auto& batches : stage_batches) stages.push_back(batches_to_json(batches));
  const config::Json j = {{"format", "ladrc-checkpoint"}, {"version", 1},
                          {"complete", complete},         {"job_source", job_source},
                          {"job_base_dir", job_base_dir}, {"only_stage", only_stage},
                          {"job_text", job_text},         {"stage_batches", stages}};
  output::write_file_atomically(path_in(dir), j.dump() + "\n", sync);
}

Checkpoint Checkpoint::load(const std::string& dir) {
  const std::string path = path_in(dir);
  const config::Json j = config::read_json_file(path);
  Checkpoint c;
  try {
    if (j.at("format") != "ladrc-checkpoint" || j.at("version") != 1)
      throw config::InputError(path + ": not a ladrc-tune checkpoint of version 1");
    c.complete = j.at("complete").get<bool>();
    c.job_source = j.at("job_source").get<std::string>();
    c.job_base_dir = j.at("job_base_dir").get<std::string>();
    c.only_stage = j.at("only_stage").get<std::string>();
    c.job_text = j.at("job_text").get<std::string>();
    for (const config::Json& stage : j.at("stage_batches")) c.stage_batches.push_back(batches_from_json(stage));
  } catch (const config::Json::exception& e) {
    throw config::InputError(path + ": damaged checkpoint: " + e.what());
  }
  return c;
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

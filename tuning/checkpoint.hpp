#pragma once
// DIR/checkpoint.json: the job as it was read, the hash of every file it was read from, and
// the cost log of every stage run so far (evaluation_log.hpp). `tune --resume DIR` rebuilds
// the run from it.
//
// A resume replays logged costs without flying them, so it is only right while the inputs
// and the log are what the run saw. Version 2 therefore records the FNV-1a 64 of every input
// file (the job, each scenario, the initial gains) and a checksum of its own content:
// load() refuses a checkpoint whose content does not match its checksum (an edited cost,
// job_text or only_stage), check_inputs() one whose inputs changed, each with exit 2 and the
// file named. Version 1 checkpoints, which hold no hashes, are refused: nothing could tell
// whether their inputs changed. Hashes catch edits and damage, not someone who recomputes
// them.

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "config/job.hpp"
#include "tuning/evaluation_log.hpp"

namespace ladrc::tuning {

struct Checkpoint {
  static constexpr int kVersion = 2;

  std::string job_text;
  std::string job_source;
  std::string job_base_dir;               // where relative scenario paths resolve; empty: built-in configs
  std::string only_stage;                 // --stage, empty for all
  std::vector<config::InputFile> inputs;  // config::Job::inputs of the run
  std::vector<std::vector<BatchRecord>> stage_batches;  // one log per stage, in job order
  bool complete = false;

  static std::string path_in(const std::string& dir) { return dir + "/checkpoint.json"; }
  // Atomic: the previous checkpoint survives a crash during the write. sync as for
  // write_file_atomically: off when the process is about to be killed.
  void save(const std::string& dir, bool sync = true) const;
  // Throws InputError naming the file when it is missing, not a checkpoint of this version,
  // or its content does not match its checksum.
  static Checkpoint load(const std::string& dir);
  // Throws InputError naming the first recorded input that is gone or changed since the
  // checkpoint in `dir` was written. Before the job is parsed, so that the message says so.
  void check_inputs(const std::string& dir) const;
  // Throws InputError unless `job` (parsed from job_text, its files read as they are now)
  // read exactly recorded inputs and has a stage for every log.
  void check_job(const config::Job& job, const std::string& dir) const;
};

// When a run writes its checkpoint to DIR: save() at every stage's end and on a stop (the
// one marked complete is saved with the outputs, tune_outputs.hpp); after_live_batch() every `every` live batches of a
// stage, but at most once a second, so that one-point NLopt batches do not turn into a write per evaluation. An empty
// DIR writes nothing (a library run that needs no files): the Checkpoint still holds every log.
class CheckpointWriter {
 public:
  // every >= 1 (config::Job::checkpoint_every, validated by the job loader).
  CheckpointWriter(const Checkpoint& checkpoint, std::string dir, int every);
  void save();
  // After the live_batches-th live batch of the current stage.
  void after_live_batch(std::size_t live_batches);

 private:
  const Checkpoint& checkpoint_;
  std::string dir_;
  std::size_t every_;
  std::chrono::steady_clock::time_point last_save_;
};

}  // namespace ladrc::tuning

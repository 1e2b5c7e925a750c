#pragma once
// DIR/checkpoint.json: the job as it was read and the cost log of every stage run so far
// (evaluation_log.hpp). `tune --resume DIR` rebuilds the run from it.

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "tuning/evaluation_log.hpp"

namespace ladrc::tuning {

struct Checkpoint {
  std::string job_text;
  std::string job_source;
  std::string job_base_dir;  // where relative scenario paths resolve; empty: built-in configs
  std::string only_stage;    // --stage, empty for all
  std::vector<std::vector<BatchRecord>> stage_batches;  // one log per stage, in job order
  bool complete = false;

  static std::string path_in(const std::string& dir) { return dir + "/checkpoint.json"; }
  // Atomic: the previous checkpoint survives a crash during the write. sync as for
  // write_file_atomically: off when the process is about to be killed.
  void save(const std::string& dir, bool sync = true) const;
  // Throws InputError naming the file when it is missing or not a checkpoint.
  static Checkpoint load(const std::string& dir);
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

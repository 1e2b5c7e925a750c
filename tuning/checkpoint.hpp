#pragma once
// DIR/checkpoint.json: the job as it was read and the cost log of every stage run so far
// (evaluation_log.hpp). `tune --resume DIR` rebuilds the run from it.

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

}  // namespace ladrc::tuning

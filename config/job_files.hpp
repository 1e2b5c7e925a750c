#pragma once
// The files a job names (scenarios, an initial gains file), read as the job's reader sees
// them: relative to the job file on disk, or, for the built-in job, from the configs compiled
// into the binary, so that `ladrc-tune tune` runs from any directory.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ladrc::config {

// What the embedded configs are called in messages and in a checkpoint's list of inputs:
// "built-in configs/scenarios/paper_ellipse.json".
inline constexpr std::string_view kBuiltinPrefix = "built-in configs/";

// The embedded configs/<relative> ("paper.json", "scenarios/paper_ellipse.json"), if any.
std::optional<std::string> embedded_config(std::string_view relative);
// The paths of every embedded config, for a did-you-mean on a missing file.
std::vector<std::string> embedded_config_paths();

// One file a job read, as a checkpoint records it (tuning/checkpoint.hpp): where, and the
// FNV-1a 64 of its bytes (config/input_file.hpp).
struct InputFile {
  std::string path;  // the path read (absolute for a job on disk), or kBuiltinPrefix + name
  std::uint64_t hash = 0;
};

struct JobFile {
  std::string path;  // as InputFile::path
  std::string text;
};

// `relative` read from disk relative to `base_dir` (an absolute path is taken as is), or from
// the embedded configs when `base_dir` is empty; nullopt when there is no such file. Throws
// InputError naming the file when it is there but not a regular file, too large, or named
// by bytes that are not UTF-8 (config/input_file.hpp).
std::optional<JobFile> read_job_file(const std::string& relative, const std::string& base_dir);
// The file at an InputFile::path as it is now (embedded or on disk); nullopt when it is gone.
std::optional<std::string> read_recorded_input(const std::string& path);

// Throws InputError unless `path` is valid UTF-8: names reach JSON outputs and checkpoints,
// which hold UTF-8 only. `what` says which path ("job file", "scenario file").
void require_utf8_path(const std::string& path, const std::string& what);

}  // namespace ladrc::config

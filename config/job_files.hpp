#pragma once
// The files a job names (scenarios, an initial gains file), read as the job's reader sees
// them: relative to the job file on disk, or, for the built-in job, from the configs compiled
// into the binary, so that `ladrc-tune tune` runs from any directory.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ladrc::config {

// The embedded configs/<relative> ("paper.json", "scenarios/paper_ellipse.json"), if any.
std::optional<std::string> embedded_config(std::string_view relative);
// The paths of every embedded config, for a did-you-mean on a missing file.
std::vector<std::string> embedded_config_paths();

// `relative` read from disk relative to `base_dir` (an absolute path is taken as is), or from
// the embedded configs when `base_dir` is empty; nullopt when there is no such file.
std::optional<std::string> read_job_file(const std::string& relative, const std::string& base_dir);

}  // namespace ladrc::config

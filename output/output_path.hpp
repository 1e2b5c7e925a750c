#pragma once
// What a single-file output (simulate --trace, --metrics, --sweep-json; report --markdown;
// tune --log-jsonl) may name, checked before any work so that a refusal costs nothing and
// changes nothing (docs/hardening.md, "Nothing that is not ours is replaced"):
//   "-"                          standard output
//   nothing, or a regular file   written atomically (atomic_file.hpp)
//   a character device, a FIFO   written through: opened and written, never replaced
//   anything else                refused: a directory, a symbolic link (even to a regular
//                                file: renaming over it would replace the link), a socket,
//                                a block device

#include <cstdio>
#include <string>
#include <vector>

#include "config/input_file.hpp"

namespace ladrc::output {

inline constexpr const char* kStandardOutputPath = "-";

enum class OutputTarget { kStandardOutput, kFile, kStream };

// Throws InputError naming `flag` and `path` when the path is refused or its directory does
// not exist.
OutputTarget check_output_path(const std::string& path, const std::string& flag);

// Throws InputError naming `flag` when `path` is the same file as one of `inputs` (on disk, or
// the same path where neither exists yet): an output never overwrites what the run reads.
void refuse_input_as_output(const std::string& path, const std::string& flag, const std::vector<std::string>& inputs);

// Throws InputError when two of `paths` (flag, path) are the same file or both "-".
void refuse_shared_outputs(const std::vector<std::pair<std::string, std::string>>& flag_paths);

// What lstat says a path is, for messages: "a directory", "a symbolic link", ...
using config::file_type_name;

// Opens a streaming output (the JSONL log) checked by check_output_path: stdout, a regular
// file truncated in place (a log is read while it grows, so it is not written atomically),
// or a character device or FIFO written through. A FIFO that nobody reads is refused at
// once rather than waited for. Throws InputError naming `flag`.
std::FILE* open_output_stream(const std::string& path, const std::string& flag);

}  // namespace ladrc::output

#pragma once
// The directory a command writes its outputs into (tune --out, report --out and its
// subfolders), created and checked before the first output is written.

#include <string>

namespace ladrc::output {

// Creates `dir` and its parents if missing. Throws InputError naming `flag` and `dir` when
// the path exists as something other than a directory, cannot be created, or is not writable.
void prepare_output_directory(const std::string& dir, const std::string& flag);

}  // namespace ladrc::output

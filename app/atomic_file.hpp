#pragma once
// Outputs are written to a temporary file beside the target and renamed over it, so a
// reader (or a crash) never sees half a file and the previous good output survives a
// failed run.

#include <string>
#include <string_view>

namespace ladrc::app {

// Throws InputError naming the path when the directory is missing or not writable.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace ladrc::app

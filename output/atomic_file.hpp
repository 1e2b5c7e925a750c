#pragma once
// Outputs are written to a temporary file beside the target and renamed over it, so a
// reader (or a crash) never sees half a file and the previous good output survives a
// failed run.

#include <string>
#include <string_view>

namespace ladrc::output {

// Throws InputError naming the path when the directory is missing or not writable.
// sync: fsync before the rename, so the file also survives a crash of the machine. Without
// it the write still survives the process being killed, and it never waits for a busy disk
// (an fsync can take seconds on a shared one, longer than mpirun's 1 s between SIGTERM and
// SIGKILL).
void write_file_atomically(const std::string& path, std::string_view content, bool sync = true);

}  // namespace ladrc::output

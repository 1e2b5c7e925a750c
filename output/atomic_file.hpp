#pragma once
// One output file, written so that a reader (or a crash) never sees half of it and the
// previous good file survives a failed run: the bytes go to a temporary file beside the
// target — unnamed (O_TMPFILE) where the file system allows, otherwise under an
// unpredictable name created exclusively (unique_name.hpp) — which is renamed over the
// target once complete. The target is what output_path.hpp allows: "-" writes standard
// output, a character device or FIFO is written through, and anything else that is not a
// regular file is refused, never renamed over. tune's outputs, which must change together,
// go through file_set.hpp instead.

#include <string>
#include <string_view>

namespace ladrc::output {

// Throws InputError naming the path when it is refused (output_path.hpp), OutputError when
// writing fails (a full disk: exit 1); no temporary file is left either way.
// sync: fsync before the rename, so the file also survives a crash of the machine. Without
// it the write still survives the process being killed, and it never waits for a busy disk
// (an fsync can take seconds on a shared one, longer than mpirun's 1 s between SIGTERM and
// SIGKILL).
void write_file_atomically(const std::string& path, std::string_view content, bool sync = true);

}  // namespace ladrc::output

#pragma once
// Files, directories and links the tool creates beside its outputs (temporary files, a new
// generation of tune's outputs) get names nobody can predict and are created exclusively, so
// that a name someone placed in advance (a symlink to a file of theirs) is never followed or
// reused: O_CREAT|O_EXCL fails on any existing name, a symlink included, and a clash is
// retried with a fresh name.

#include <string>
#include <string_view>

namespace ladrc::output {

// 12 characters of [A-Za-z0-9] from the kernel's random source (about 71 bits).
std::string random_name_part();
// Whether `name` is `prefix` followed by exactly what random_name_part() makes: how a clean-up
// tells what a run of ours created from a name of the user's that merely starts alike.
bool is_unique_name(std::string_view name, std::string_view prefix);

struct CreatedFile {
  int fd = -1;       // open for writing, close-on-exec
  std::string name;  // relative to the directory it was created in
};

// `prefix + random + suffix` in the directory `dir_fd`, mode 0666 less the umask. `what` names
// the output in the OutputError thrown when creation fails for any reason but a clash.
CreatedFile create_unique_file(int dir_fd, std::string_view prefix, std::string_view suffix, const std::string& what);
// The same for a directory (mode 0777 less the umask); returns its name.
std::string create_unique_directory(int dir_fd, std::string_view prefix, const std::string& what);
// The same for a symbolic link to `target`; returns its name.
std::string create_unique_symlink(int dir_fd, std::string_view prefix, const std::string& target,
                                  const std::string& what);

}  // namespace ladrc::output

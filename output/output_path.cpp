#include "output/output_path.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "config/input_error.hpp"
#include "output/output_error.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;

std::string parent_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code error;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, error), error);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b, error), error);
  return !error && pa == pb;
}

}  // namespace

OutputTarget check_output_path(const std::string& path, const std::string& flag) {
  if (path == kStandardOutputPath) return OutputTarget::kStandardOutput;
  const std::string named = flag + " " + path;
  if (path.empty() || fs::path(path).filename().empty() || path.back() == '/')
    throw config::InputError(named + ": is a directory, expected a file name");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISREG(st.st_mode)) return OutputTarget::kFile;
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return OutputTarget::kStream;
    throw config::InputError(named + ": exists and is " + file_type_name(st.st_mode) +
                             "; an output replaces only a regular file (or writes through a FIFO or character "
                             "device): remove it or choose another name");
  }
  if (errno != ENOENT) throw config::InputError(named + ": cannot be checked (" + std::strerror(errno) + ")");
  const std::string parent = parent_of(path);
  struct stat pst {};
  if (::stat(parent.c_str(), &pst) != 0 || !S_ISDIR(pst.st_mode))
    throw config::InputError(named + ": directory " + parent + " does not exist");
  if (::access(parent.c_str(), W_OK) != 0)
    throw config::InputError(named + ": directory " + parent + " is not writable");
  return OutputTarget::kFile;
}

void refuse_input_as_output(const std::string& path, const std::string& flag, const std::vector<std::string>& inputs) {
  if (path == kStandardOutputPath) return;
  for (const std::string& input : inputs) {
    if (!input.empty() && same_file(path, input))
      throw config::InputError(flag + " " + path + ": is an input of this run (" + input +
                               "); an output never overwrites what the run reads");
  }
}

void refuse_shared_outputs(const std::vector<std::pair<std::string, std::string>>& flag_paths) {
  for (std::size_t i = 0; i < flag_paths.size(); ++i) {
    for (std::size_t j = i + 1; j < flag_paths.size(); ++j) {
      const auto& [fa, a] = flag_paths[i];
      const auto& [fb, b] = flag_paths[j];
      if (a.empty() || b.empty()) continue;
      if (a == b || (a != kStandardOutputPath && b != kStandardOutputPath && same_file(a, b)))
        throw config::InputError(fa + " and " + fb + ": both name " + a + "; give each output its own file");
    }
  }
}

std::FILE* open_output_stream(const std::string& path, const std::string& flag) {
  const std::string named = flag + " " + path;
  if (check_output_path(path, flag) == OutputTarget::kStandardOutput) return stdout;
  // The path passed the check: what fails from here is the writing (exit 1), not the argument.
  // O_NONBLOCK: a FIFO without a reader fails with ENXIO instead of blocking the open; it is
  // cleared before writing. O_NOFOLLOW: a symlink placed after the check is not followed.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == ENXIO) throw OutputError(named + ": is a FIFO that no process is reading; nothing written");
    throw OutputError(named + ": cannot write (" + std::strerror(errno) + ")");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !(S_ISREG(st.st_mode) || S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
    ::close(fd);
    throw config::InputError(named + ": is not a file an output may write");
  }
  if (S_ISREG(st.st_mode) && ::ftruncate(fd, 0) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    throw OutputError(named + ": cannot write (" + reason + ")");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    ::close(fd);
    throw OutputError(named + ": cannot write (" + std::strerror(errno) + ")");
  }
  return f;
}

}  // namespace ladrc::output

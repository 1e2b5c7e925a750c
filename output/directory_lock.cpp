#include "output/directory_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "config/input_error.hpp"

namespace ladrc::output {
namespace {

// The pid the holder wrote, or "" while it has not yet written it.
std::string holder_pid(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  // A holder that locked without recording yet (a resume reading its checkpoint) leaves the
  // pid of the run before it, which has ended: not the holder.
  char* end = nullptr;
  const long number = pid.empty() ? 0 : std::strtol(pid.c_str(), &end, 10);
  if (number <= 0 || *end != '\0' || (::kill(static_cast<pid_t>(number), 0) != 0 && errno == ESRCH)) return "";
  return pid;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& flag)
    : DirectoryLock(dir, flag, Holder::kRecordNow) {}

DirectoryLock::DirectoryLock(const std::string& dir, const std::string& flag, Holder holder) {
  const std::string path = (std::filesystem::path(dir) / kFileName).string();
  fd_ = FileDescriptor(::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC, 0666));
  if (!fd_.valid())
    throw config::InputError(flag + " " + dir + ": cannot open its lock file " + path + " (" + std::strerror(errno) +
                             ")");
  if (::flock(fd_.get(), LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK)
      throw config::InputError(flag + " " + dir + ": cannot lock " + path + " (" + std::strerror(errno) + ")");
    const std::string pid = holder_pid(fd_.get());
    throw config::InputError(flag + " " + dir + ": another ladrc-tune run (" +
                             (pid.empty() ? std::string("pid not yet recorded") : "pid " + pid) +
                             ") is writing into it; wait for it to end or choose another --out");
  }
  if (holder == Holder::kRecordNow) record_holder();
}

void DirectoryLock::record_holder() {
  const std::string pid = std::to_string(::getpid()) + "\n";
  // The pid is a courtesy for the message above; a failure to record it changes nothing.
  if (::ftruncate(fd_.get(), 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_.get(), pid.data(), pid.size(), 0);
  }
}

}  // namespace ladrc::output

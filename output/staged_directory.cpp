#include "output/staged_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "config/input_error.hpp"
#include "output/output_error.hpp"
#include "output/unique_name.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;

std::string stage_prefix(const fs::path& dir) { return "." + dir.filename().string() + ".staged-"; }

[[noreturn]] void fail(const std::string& what, const char* doing, int error) {
  throw OutputError(what + ": " + doing + " (" + std::strerror(error) + ")");
}

// An flock on the directory `path`, or an invalid descriptor when another run holds it.
FileDescriptor lock_directory(const std::string& path) {
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (fd.valid() && ::flock(fd.get(), LOCK_EX | LOCK_NB) != 0) return FileDescriptor();
  return fd;
}

// The pid that /proc/locks lists for an flock on the inode open as `fd`, "" when it lists
// none (another kernel's format, or the holder just ended).
std::string flock_holder(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return "";
  std::FILE* locks = std::fopen("/proc/locks", "re");
  if (!locks) return "";
  // "1: FLOCK  ADVISORY  WRITE 4242 fd:01:1835023 0 EOF": the device in hex, the inode in decimal.
  char line[256];
  std::string pid;
  while (pid.empty() && std::fgets(line, sizeof line, locks)) {
    char kind[16], mode[16], access[16], device_inode[64];
    long holder = 0;
    if (std::sscanf(line, "%*s %15s %15s %15s %ld %63s", kind, mode, access, &holder, device_inode) != 5) continue;
    unsigned major_number = 0, minor_number = 0;
    unsigned long long inode = 0;
    if (std::string(kind) != "FLOCK" ||
        std::sscanf(device_inode, "%x:%x:%llu", &major_number, &minor_number, &inode) != 3)
      continue;
    if (inode == st.st_ino && major_number == major(st.st_dev) && minor_number == minor(st.st_dev))
      pid = std::to_string(holder);
  }
  std::fclose(locks);
  return pid;
}

// Stages beside `dir` that no live run holds: a run killed before its exchange left its new
// tree, one killed after it the previous tree. Only while `dir` itself exists, so that the
// one case that may leave it missing (the two-rename fallback below) keeps the previous tree.
void remove_stale_stages(const fs::path& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) return;
  const std::string prefix = stage_prefix(dir);
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path(), error)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && fs::is_directory(e.symlink_status(error))) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) {
    const FileDescriptor held = lock_directory(p.string());
    if (held.valid()) fs::remove_all(p, error);
  }
}

// Puts into `to` (in the stage) what `from` (in the old tree) holds and the stage does not:
// directories as directories, links as links, anything else as a hard link to the same inode
// (a copy where the file system has none), so the old tree's entries survive its removal.
void carry(const fs::path& from, const fs::path& to) {
  std::error_code ignored, error;  // a missing `to` is the usual case, not an error
  const fs::file_status source = fs::symlink_status(from, ignored);
  const fs::file_status present = fs::symlink_status(to, ignored);
  if (fs::is_directory(source)) {
    if (!fs::exists(present)) {
      fs::create_directory(to, from, error);
      if (error) throw OutputError(to.string() + ": cannot create (" + error.message() + ")");
    } else if (!fs::is_directory(present)) {
      return;  // the new tree writes a file where the old had a directory: the new one wins
    }
    for (const fs::directory_entry& e : fs::directory_iterator(from, error)) carry(e.path(), to / e.path().filename());
    if (error) throw OutputError(from.string() + ": cannot read (" + error.message() + ")");
    return;
  }
  if (fs::exists(present) || fs::is_symlink(present)) return;  // written by this run
  if (fs::is_symlink(source)) {
    fs::copy_symlink(from, to, error);
  } else if (::link(from.c_str(), to.c_str()) != 0) {
    fs::copy_file(from, to, error);
  }
  if (error) throw OutputError(from.string() + ": cannot keep in the new tree (" + error.message() + ")");
}

// fsync of every regular file and directory of the tree, so that the exchange never makes
// visible a tree whose bytes a crash could still lose.
void sync_tree(const fs::path& root) {
  std::error_code error;
  std::vector<fs::path> paths{root};
  for (fs::recursive_directory_iterator it(root, error), end; !error && it != end; it.increment(error)) {
    const fs::file_status status = it->symlink_status(error);
    if (fs::is_regular_file(status) || fs::is_directory(status)) paths.push_back(it->path());
  }
  if (error) throw OutputError(root.string() + ": cannot read (" + error.message() + ")");
  for (const fs::path& p : paths) {
    const FileDescriptor fd(::open(p.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
    if (!fd.valid() || ::fsync(fd.get()) != 0) fail(p.string(), "write failed", errno);
  }
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& dir, const std::string& flag) {
  const std::string named = flag + " " + dir;
  std::error_code error;
  const fs::path given = fs::absolute(dir.empty() ? std::string(".") : dir, error);
  const fs::file_status status = fs::status(given, error);
  if (fs::exists(status) && !fs::is_directory(status))
    throw config::InputError(named + ": exists and is not a directory");
  const fs::path resolved = fs::weakly_canonical(given, error);
  if (error) throw config::InputError(named + ": cannot resolve (" + error.message() + ")");
  const fs::path cwd = fs::canonical(fs::current_path(error), error);
  const auto [end, ignored] = std::mismatch(resolved.begin(), resolved.end(), cwd.begin(), cwd.end());
  if (!error && end == resolved.end())
    throw config::InputError(named +
                             ": is the working directory or one of its parents, and the report replaces its "
                             "--out directory whole: give a directory of its own (the default is ./report)");
  if (resolved.filename().empty() || resolved == resolved.root_path())
    throw config::InputError(named + ": must name a directory below another");
  dir_ = resolved.string();
  // One run per --out: an flock on the directory itself. The exchange hands its name to our
  // stage, which we also hold, so a second run is refused before the commit and after it.
  if (fs::is_directory(status)) {
    out_lock_ = FileDescriptor(::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (out_lock_.valid() && ::flock(out_lock_.get(), LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = flock_holder(out_lock_.get());
      throw config::InputError(named + ": another ladrc-tune run (" +
                               (pid.empty() ? std::string("pid unknown") : "pid " + pid) +
                               ") is writing into it; wait for it to end or choose another --out");
    }
  }
  const fs::path parent = resolved.parent_path();
  fs::create_directories(parent, error);
  if (error) throw config::InputError(named + ": cannot create " + parent.string() + " (" + error.message() + ")");
  if (::access(parent.c_str(), W_OK) != 0)
    throw config::InputError(named + ": its parent " + parent.string() + " is not writable");
  remove_stale_stages(resolved);
  const FileDescriptor parent_fd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!parent_fd.valid()) fail(parent.string(), "cannot open", errno);
  stage_ = (parent / create_unique_directory(parent_fd.get(), stage_prefix(resolved), dir_)).string();
  stage_lock_ = lock_directory(stage_);
  if (!stage_lock_.valid()) fail(stage_, "cannot lock", errno);
}

StagedDirectory::~StagedDirectory() {
  // Before the commit the unfinished new tree, after it the previous one.
  std::error_code ignored;
  if (!stage_.empty()) fs::remove_all(stage_, ignored);
}

void StagedDirectory::commit() {
  std::error_code error;
  const bool exists = fs::is_directory(fs::symlink_status(dir_, error));
  if (exists) carry(dir_, stage_);
  sync_tree(stage_);
  if (!exists) {
    if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_NOREPLACE) != 0 &&
        (errno != EINVAL || ::rename(stage_.c_str(), dir_.c_str()) != 0))
      fail(dir_, "cannot create", errno);
    stage_.clear();
  } else if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS) fail(dir_, "cannot replace", errno);
    // A file system without the exchange (some network ones): two renames, with a moment in
    // which DIR is missing and the previous tree waits beside it under the stage prefix.
    const fs::path parent = fs::path(dir_).parent_path();
    const FileDescriptor parent_fd(::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    const std::string previous = (parent / create_unique_directory(parent_fd.get(), stage_prefix(dir_), dir_)).string();
    if (::rename(dir_.c_str(), previous.c_str()) != 0) {
      const int e = errno;
      ::rmdir(previous.c_str());
      fail(dir_, "cannot replace", e);
    }
    if (::rename(stage_.c_str(), dir_.c_str()) != 0) {
      const int e = errno;
      ::rename(previous.c_str(), dir_.c_str());
      fail(dir_, "cannot replace", e);
    }
    fs::remove_all(stage_, error);
    stage_ = previous;
  }
  const FileDescriptor parent_fd(::open(fs::path(dir_).parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (parent_fd.valid()) ::fsync(parent_fd.get());
}

}  // namespace ladrc::output

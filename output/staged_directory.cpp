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
#include <optional>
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

// Stages of ours beside `dir`: exactly the names create_unique_directory gives, owned by
// this user, so a directory of the user's that merely starts alike is never touched.
std::vector<fs::path> stages_beside(const fs::path& dir) {
  std::error_code error;
  std::vector<fs::path> stages;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path(), error)) {
    struct stat st {};
    if (is_unique_name(e.path().filename().string(), stage_prefix(dir)) && ::lstat(e.path().c_str(), &st) == 0 &&
        S_ISDIR(st.st_mode) && st.st_uid == ::geteuid())
      stages.push_back(e.path());
  }
  return stages;
}

// Stages no live run holds: a run killed before its exchange left its new tree, one killed
// after it the previous tree.
void remove_stale_stages(const fs::path& dir) {
  std::error_code error;
  for (const fs::path& p : stages_beside(dir)) {
    const FileDescriptor held = lock_directory(p.string());
    if (held.valid()) fs::remove_all(p, error);
  }
}

// Puts into `to` (in the stage) what `from` (in the old tree) holds that is not ours and
// that the stage lacks: directories as directories with their mode and owner, links as
// links, anything else as a hard link to the same inode, so the old tree's entries survive
// its removal. A directory of the old tree where the new one wrote a file is refused rather
// than dropped with the old tree.
void carry(const fs::path& from, const fs::path& to, const fs::path& relative, const StagedDirectory::IsOurs& is_ours) {
  if (!relative.empty() && is_ours(relative)) return;
  std::error_code ignored, error;  // a missing `to` is the usual case, not an error
  struct stat source {};
  if (::lstat(from.c_str(), &source) != 0) return;  // gone meanwhile
  const fs::file_status present = fs::symlink_status(to, ignored);
  if (S_ISDIR(source.st_mode)) {
    if (!fs::exists(present)) {
      if (::mkdir(to.c_str(), 0700) != 0) fail(to.string(), "cannot create", errno);
      ::chmod(to.c_str(), source.st_mode & 07777);
      [[maybe_unused]] const int owned = ::lchown(to.c_str(), source.st_uid, source.st_gid);  // root only
    } else if (!fs::is_directory(present)) {
      throw OutputError(from.string() +
                        ": is a directory where the new tree writes a file; nothing replaced: move "
                        "it away and run again");
    }
    for (const fs::directory_entry& e : fs::directory_iterator(from, error))
      carry(e.path(), to / e.path().filename(), relative / e.path().filename(), is_ours);
    if (error) throw OutputError(from.string() + ": cannot read (" + error.message() + ")");
    return;
  }
  if (fs::exists(present) || fs::is_symlink(present)) return;  // written by this run
  if (S_ISLNK(source.st_mode)) {
    fs::copy_symlink(from, to, error);
  } else if (::link(from.c_str(), to.c_str()) != 0) {
    fs::copy_file(from, to, error);  // hard links refused (protected_hardlinks, some FUSE file systems)
  }
  if (error) throw OutputError(from.string() + ": cannot keep in the new tree (" + error.message() + ")");
}

// fsync of every regular file and directory the run wrote, before anything is carried, so
// that the exchange never makes visible a tree whose bytes a crash could still lose.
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

void sync_directory(const fs::path& dir) {
  const FileDescriptor fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.valid()) ::fsync(fd.get());
}

// The first entry under `root` (itself included) on another file system than `device`.
std::optional<fs::path> first_mount_point(const fs::path& root, dev_t device) {
  std::error_code error;
  struct stat st {};
  if (::lstat(root.c_str(), &st) == 0 && st.st_dev != device) return root;
  for (fs::recursive_directory_iterator it(root, error), end; !error && it != end; it.increment(error)) {
    if (::lstat(it->path().c_str(), &st) == 0 && st.st_dev != device) return it->path();
  }
  return std::nullopt;
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& dir, const std::string& flag, IsOurs is_ours)
    : is_ours_(std::move(is_ours)) {
  const std::string named = flag + " " + dir;
  std::error_code error;
  fs::path given = fs::absolute(dir.empty() ? std::string(".") : dir, error).lexically_normal();
  if (given.filename().empty()) given = given.parent_path();  // "new/": the directory new
  const fs::file_status link = fs::symlink_status(given, error);
  const fs::file_status status = fs::status(given, error);
  if (fs::is_symlink(link) && !fs::exists(status))
    throw config::InputError(named +
                             ": is a symbolic link to nothing; make the directory it names, or choose another "
                             "--out");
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
  const fs::path parent = resolved.parent_path();
  fs::create_directories(parent, error);
  if (error) throw config::InputError(named + ": cannot create " + parent.string() + " (" + error.message() + ")");
  if (::access(parent.c_str(), W_OK) != 0)
    throw config::InputError(named + ": its parent " + parent.string() +
                             " is not writable, and the report writes its new tree beside --out");
  const bool exists = fs::is_directory(status);
  if (exists) {
    struct stat parent_st {};
    ::stat(parent.c_str(), &parent_st);
    if (const std::optional<fs::path> mount = first_mount_point(resolved, parent_st.st_dev))
      throw config::InputError(named + ": " + mount->string() +
                               " is on another file system than --out's parent, and the report replaces --out whole "
                               "by a rename, which cannot cross file systems: choose a directory inside it");
    // One run per --out: an flock on the directory itself. The exchange hands its name to
    // our stage, which we also hold, so a second run is refused before the commit and after.
    out_lock_ = FileDescriptor(::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (out_lock_.valid() && ::flock(out_lock_.get(), LOCK_EX | LOCK_NB) != 0) {
      const std::string pid = flock_holder(out_lock_.get());
      throw config::InputError(named + ": another ladrc-tune run (" +
                               (pid.empty() ? std::string("pid unknown") : "pid " + pid) +
                               ") is writing into it; wait for it to end or choose another --out");
    }
    remove_stale_stages(resolved);
  } else {
    // Missing while a tree of ours waits beside it: a two-rename replacement (below) was
    // interrupted between its renames, and that tree is the previous report.
    for (const fs::path& p : stages_beside(resolved)) {
      const FileDescriptor held = lock_directory(p.string());
      if (held.valid())
        throw config::InputError(named + ": is missing while " + p.string() +
                                 " waits beside it (a replacement on a file system without exchange was interrupted): "
                                 "move it back to " +
                                 dir_ + " or remove it, then run again");
    }
  }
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

std::string StagedDirectory::shown(std::string message) const {
  for (std::size_t at = message.find(stage_); !stage_.empty() && at != std::string::npos;
       at = message.find(stage_, at + dir_.size()))
    message.replace(at, stage_.size(), dir_);
  return message;
}

void StagedDirectory::commit() {
  struct stat old {};
  const bool exists = ::lstat(dir_.c_str(), &old) == 0 && S_ISDIR(old.st_mode);
  try {
    sync_tree(stage_);
  } catch (const OutputError& e) {
    throw OutputError(shown(e.what()));
  }
  if (exists) {
    carry(dir_, stage_, "", is_ours_);
    // --out keeps its mode and owner (a private report stays private).
    ::chmod(stage_.c_str(), old.st_mode & 07777);
    [[maybe_unused]] const int owned = ::chown(stage_.c_str(), old.st_uid, old.st_gid);  // root only
    sync_directory(stage_);
  }
  if (!exists) {
    if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_NOREPLACE) != 0 &&
        (errno != EINVAL || ::rename(stage_.c_str(), dir_.c_str()) != 0))
      fail(dir_, "cannot create", errno);
    stage_.clear();
  } else if (::renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS) fail(dir_, "cannot replace", errno);
    // A file system without the exchange (some network ones): two renames, with a moment in
    // which DIR is missing and the previous tree waits beside it under the stage prefix,
    // which the next run reports instead of removing.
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
      if (::rename(previous.c_str(), dir_.c_str()) != 0)
        throw OutputError(dir_ + ": cannot replace (" + std::strerror(e) + "), and the previous tree could not be " +
                          "moved back from " + previous);
      fail(dir_, "cannot replace", e);
    }
    stage_ = previous;
  }
  sync_directory(fs::path(dir_).parent_path());
}

}  // namespace ladrc::output

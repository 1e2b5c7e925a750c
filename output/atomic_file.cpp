#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "config/input_error.hpp"
#include "output/file_descriptor.hpp"
#include "output/output_error.hpp"
#include "output/output_path.hpp"
#include "output/unique_name.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const char* doing, int error) {
  throw OutputError(path + ": " + doing + " (" + std::strerror(error) + ")");
}

void write_standard_output(std::string_view content) {
  const bool ok = std::fwrite(content.data(), 1, content.size(), stdout) == content.size() && std::fflush(stdout) == 0;
  if (!ok) fail("- (standard output)", "write failed", errno);
}

void write_through(const std::string& path, std::string_view content) {
  // O_NONBLOCK so that a FIFO nobody reads fails with ENXIO instead of hanging the run.
  FileDescriptor fd(::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) {
    if (errno == ENXIO) throw OutputError(path + ": is a FIFO that no process is reading; nothing written");
    fail(path, "cannot write", errno);
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0 || !(S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)))
    throw config::InputError(path + ": changed into " + file_type_name(st.st_mode) + " while the run was writing");
  ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
  if (const int error = write_all(fd.get(), content)) fail(path, "write failed", error);
  if (const int error = fd.close()) fail(path, "write failed", error);
}

// The temporary file, until it is renamed over the target: removed on any failure.
class TempFile {
 public:
  TempFile(int dir_fd, std::string what) : dir_fd_(dir_fd), what_(std::move(what)) {}
  ~TempFile() {
    if (!name_.empty()) ::unlinkat(dir_fd_, name_.c_str(), 0);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  // Fills an unnamed file when the file system has O_TMPFILE, else a named one; after it
  // the file has a name (name()), complete and synced as asked.
  void fill(std::string_view prefix, std::string_view content, bool sync) {
    FileDescriptor fd(::openat(dir_fd_, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666));
    if (fd.valid()) {
      write_and_close(fd, content, sync);
      // A name for the finished file. /proc/self/fd is how an unprivileged process links an
      // O_TMPFILE file (AT_EMPTY_PATH needs CAP_DAC_READ_SEARCH); where /proc is missing the
      // bytes are written again under a name.
      if (link_unnamed(fd, prefix)) {
        if (const int error = fd.close()) fail(what_, "write failed", error);
        return;
      }
    }
    CreatedFile created = create_unique_file(dir_fd_, prefix, ".tmp", what_);
    name_ = created.name;
    FileDescriptor named(created.fd);
    write_and_close(named, content, sync);
  }
  const std::string& name() const { return name_; }
  void renamed() { name_.clear(); }

 private:
  void write_and_close(FileDescriptor& fd, std::string_view content, bool sync) {
    if (const int error = write_all(fd.get(), content)) fail(what_, "write failed", error);
    if (sync && ::fsync(fd.get()) != 0) fail(what_, "write failed", errno);
    if (name_.empty()) return;  // the unnamed file stays open until it is linked
    if (const int error = fd.close()) fail(what_, "write failed", error);
  }

  bool link_unnamed(FileDescriptor& fd, std::string_view prefix) {
    const std::string proc = "/proc/self/fd/" + std::to_string(fd.get());
    for (int attempt = 0; attempt < 100; ++attempt) {
      const std::string name = std::string(prefix) + random_name_part() + ".tmp";
      if (::linkat(AT_FDCWD, proc.c_str(), dir_fd_, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        name_ = name;
        return true;
      }
      if (errno != EEXIST) return false;
    }
    return false;
  }

  int dir_fd_;
  std::string what_;
  std::string name_;
};

}  // namespace

void write_file_atomically(const std::string& path, std::string_view content, bool sync) {
  const fs::path target(path);
  if (path == kStandardOutputPath) return write_standard_output(content);
  if (target.filename().empty()) throw config::InputError(path + ": is a directory, expected a file name");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return write_through(path, content);
    if (!S_ISREG(st.st_mode))
      throw config::InputError(path + ": exists and is " + file_type_name(st.st_mode) +
                               "; an output replaces only a regular file: remove it or choose another name");
  }
  const std::string dir = target.parent_path().string();
  const FileDescriptor dir_fd = open_directory(dir);
  if (!dir_fd.valid()) fail(path, "cannot write into its directory", errno);
  const std::string base = target.filename().string();
  TempFile temp(dir_fd.get(), path);
  temp.fill("." + base + ".", content, sync);
  if (::renameat(dir_fd.get(), temp.name().c_str(), dir_fd.get(), base.c_str()) != 0)
    fail(path, "cannot replace", errno);
  temp.renamed();
  if (sync) ::fsync(dir_fd.get());
}

}  // namespace ladrc::output

#pragma once
// A POSIX file descriptor owned by one object (closed once, on destruction) and the two
// things the writers here do with one: write a whole buffer, and sync.

#include <string_view>

namespace ladrc::output {

class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor();
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(other.release()) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept;
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  // Closes now; returns 0 or the errno of a failed close (NFS reports write errors there).
  int close();

 private:
  int fd_ = -1;
};

// 0, or the errno of the write that failed (ENOSPC on a full disk); retries short writes
// and EINTR.
int write_all(int fd, std::string_view bytes);

// The directory `dir` ("" is ".") opened for *at() calls and fsync; invalid with errno set
// when it cannot be opened. A symlink naming the directory itself is followed: the user
// named it (`--out` on a scratch disk through a link), while every entry written inside is
// opened with *at() and O_NOFOLLOW, so no link placed there is followed.
FileDescriptor open_directory(const std::string& dir);

}  // namespace ladrc::output

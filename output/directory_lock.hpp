#pragma once
// One run per output directory: an advisory lock (flock) on DIR/.lock, held for the life of
// the process, with the holder's pid written into the file so that a second run can say who
// holds it. The kernel drops the lock when the process ends, however it ends (kill -9
// included), so a stale lock file never blocks anyone; the file itself stays, because
// removing it would let a third run lock a fresh file while the second still holds the old.

#include <string>

#include "output/file_descriptor.hpp"

namespace ladrc::output {

class DirectoryLock {
 public:
  // Locks `dir` (which must exist). Throws InputError naming `flag`, `dir` and the pid of the
  // holder when another process holds the lock, or when DIR/.lock cannot be opened (a
  // symbolic link placed there is not followed).
  DirectoryLock(const std::string& dir, const std::string& flag);

  // Locks without writing the pid yet: a run that may still be refused (a resume whose
  // checkpoint is read under the lock) leaves DIR as it found it until record_holder().
  enum class Holder { kRecordNow, kRecordLater };
  DirectoryLock(const std::string& dir, const std::string& flag, Holder holder);
  // Writes this process's pid into the lock file, for a second run's message.
  void record_holder();

  static constexpr const char* kFileName = ".lock";

 private:
  FileDescriptor fd_;
};

}  // namespace ladrc::output

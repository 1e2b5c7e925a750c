#pragma once
// A directory of outputs replaced as a whole (the report's --out: report.md, claims, figure
// data, scripts, pictures, traces): the new tree is written into a stage beside it, then
// exchanged with the old one in one renameat2(RENAME_EXCHANGE), so that after SIGKILL at any
// moment or a full disk the directory holds the whole new tree or the whole previous one
// (docs/hardening.md, "report's outputs land as a set").
//
//   PARENT/NAME/                     the directory readers open, a real directory throughout
//   PARENT/.NAME.staged-XXXXXXXXXXXX the stage: written, synced, then exchanged with NAME;
//                                    afterwards it holds the previous tree and is removed
//
// Every entry of the old tree that the new one does not write (a .gitignore, a --retune's
// tune/ directory, a file of the user's) is carried into the stage as a hard link (a
// directory as a tree of them) before the exchange, so nothing the run does not write is lost.

#include <string>

#include "output/file_descriptor.hpp"

namespace ladrc::output {

class StagedDirectory {
 public:
  // Resolves `dir` (following links to the directory it names), removes stages that runs
  // killed mid-way left beside it, and creates this run's stage. Throws InputError naming
  // `flag` when `dir` exists and is not a directory, is the working directory or one of its
  // parents (it is replaced whole), its parent cannot be written, or another run holds it
  // (naming that run's pid).
  StagedDirectory(const std::string& dir, const std::string& flag);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where the new tree is written: private to this run until the commit.
  const std::string& path() const { return stage_; }
  // Where it lands (absolute).
  const std::string& target() const { return dir_; }

  // Carries what the new tree does not write, syncs it and exchanges it with the directory;
  // removes the previous tree. Throws OutputError naming the path when that fails, the
  // directory then left as it was.
  void commit();

 private:
  std::string dir_;
  std::string stage_;
  FileDescriptor out_lock_;    // flock on the directory as it was: one run per --out
  FileDescriptor stage_lock_;  // flock on the stage: a run beside ours does not remove it
};

}  // namespace ladrc::output

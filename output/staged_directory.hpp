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
// Entries of the old tree that are not the run's own outputs (a .gitignore, a --retune's
// tune/ directory, a file of the user's) are carried into the stage as hard links (a
// directory as a tree of them) before the exchange, with the directory's mode and owner, so
// nothing the run does not own is lost; the run's own earlier outputs are not carried, so a
// picture not drawn this time is gone with the report that drew it.

#include <filesystem>
#include <functional>
#include <string>

#include "output/file_descriptor.hpp"

namespace ladrc::output {

class StagedDirectory {
 public:
  // Whether an entry of the old tree (relative to it) is an output of the run, which the new
  // tree replaces or drops.
  using IsOurs = std::function<bool(const std::filesystem::path& relative)>;

  // Resolves `dir` (following links to the directory it names), takes the lock on it (one
  // run per directory), removes stages that runs killed mid-way left beside it, and creates
  // this run's stage. Throws InputError naming `flag` when `dir` exists and is not a
  // directory (or is a link to nothing), is the working directory or one of its parents (it
  // is replaced whole), is a mount point or holds one (a rename cannot cross file systems),
  // its parent cannot be written, another run holds it (naming that run's pid), or it is
  // missing while a previous tree waits beside it (an interrupted two-rename replacement).
  StagedDirectory(const std::string& dir, const std::string& flag, IsOurs is_ours);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where the new tree is written: private to this run until the commit.
  const std::string& path() const { return stage_; }
  // Where it lands (absolute).
  const std::string& target() const { return dir_; }
  // `message` with the stage's path shown as the directory's, for an error the user reads.
  std::string shown(std::string message) const;

  // Syncs the new tree, carries what is not ours from the old one and exchanges the two;
  // removes the previous tree. Throws OutputError naming the path when that fails (an entry
  // of the user's where the new tree writes a file, a full disk), the directory then left as
  // it was.
  void commit();

 private:
  std::string dir_;
  std::string stage_;
  IsOurs is_ours_;
  FileDescriptor out_lock_;    // flock on the directory as it was: one run per --out
  FileDescriptor stage_lock_;  // flock on the stage: a run beside ours does not remove it
};

}  // namespace ladrc::output

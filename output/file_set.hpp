#pragma once
// A set of output files (tune's gains.json, gains.hpp, tables, history, metrics) that
// replaces the previous set in its directory in one atomic step, so that after SIGKILL at any
// moment, a full disk or a name occupied mid-run, the directory holds the whole new set or the
// whole previous one, never a mix (docs/hardening.md, "tune's outputs land as a set"):
//
//   DIR/.gen-XXXXXXXXXXXX/   a generation: every file of one set, written and synced first
//   DIR/.current             symlink to the committed generation; the commit renames a new
//                            link over it, the one step that switches every file at once
//   DIR/NAME                 symlink to .current/NAME for each file of the set, made once and
//                            never changed: readers open DIR/gains.json as before
//
// A rename cannot replace a non-empty directory and DIR may be "." or a directory of the
// user's, so the set is switched by a link inside DIR rather than by exchanging directories.

#include <string>
#include <vector>

#include "output/file_descriptor.hpp"

namespace ladrc::output {

struct SetFile {
  std::string name;  // a plain file name, no '/'
  std::string content;
};

// Throws InputError naming `flag` and the path when DIR/NAME or DIR/.current exists as
// something the set may not replace: anything but a regular file (an output of a version
// before generations, adopted into one at the next commit) or the set's own link. Changes
// nothing; a missing DIR passes.
void check_file_set(const std::string& dir, const std::vector<std::string>& names, const std::string& flag);

// Removes what a run killed mid-way left: generations .current does not name, link
// temporaries, and temporary files of `names` (atomic_file.hpp's `.NAME.XXXX.tmp` and the
// `.NAME.tmp.PID` of earlier versions). Only with DIR locked (directory_lock.hpp).
void remove_stale_generations(const std::string& dir, const std::vector<std::string>& names);

// One set being written: a new generation, private to this run until the commit, that
// receives the set's files (and files another program writes there by name, such as
// gnuplot's pictures), then replaces the previous set in one step. Destroyed uncommitted
// (an exception, a refusal), it removes the generation and leaves the previous set whole.
class StagedFileSet {
 public:
  // Throws InputError when a name of `names` (every name the set may hold) is occupied by
  // something not ours (check_file_set). The set holds what write() and adopt() give it.
  StagedFileSet(std::string dir, const std::vector<std::string>& names);
  ~StagedFileSet();
  StagedFileSet(const StagedFileSet&) = delete;
  StagedFileSet& operator=(const StagedFileSet&) = delete;

  // The generation's directory: a fresh, unpredictable name that only this run writes into.
  std::string path() const;
  // Writes a file of the set; throws OutputError naming DIR/NAME when writing fails.
  void write(const SetFile& file);
  // Takes into the set a file that another program wrote into path() (synced here).
  void adopt(const std::string& name);
  // Switches .current to the generation and removes the previous one; a name the previous
  // set had and this one has not (a plot not drawn this time) loses its link. Throws
  // OutputError or InputError as commit_file_set.
  void commit();

 private:
  std::string dir_;
  FileDescriptor dir_fd_;
  std::string generation_;
  FileDescriptor generation_fd_;
  std::vector<std::string> names_;
};

// Writes `files` into a new generation, syncs it, switches .current to it and removes the
// previous generation. Throws OutputError naming DIR/NAME when writing fails, InputError when
// a name was occupied during the run; either way the previous set is untouched and the new
// generation removed.
void commit_file_set(const std::string& dir, const std::vector<SetFile>& files);

}  // namespace ladrc::output

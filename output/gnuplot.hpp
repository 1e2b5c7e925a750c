#pragma once
// Running gnuplot: the one way the tool starts it (fork and exec, no shell, so that no file
// name is ever parsed as a command), for the report's figures and compare's convergence
// plot. gnuplot opens its picture by name, following whatever link sits there, so it runs
// only in a directory private to the run (a set's generation, a staged report tree) that
// is committed whole afterwards: no temporary name in a shared directory to guess, and a
// failed run leaves no half-drawn PNG in the set.

#include <string>

namespace ladrc::output {

struct PlotRun {
  bool drawn = false;
  std::string message;  // why not, when not drawn (gnuplot missing, its error)
};

// Runs `gnuplot script` in `directory` (private to this run), its stderr to `log_file`
// (discarded when empty, removed when gnuplot succeeds); `png` is the picture the script
// draws, removed when gnuplot fails or draws nothing. All three relative to `directory`.
PlotRun run_gnuplot(const std::string& gnuplot, const std::string& directory, const std::string& script,
                    const std::string& png, const std::string& log_file);

// Whether `gnuplot` can be started at all (exec of `gnuplot --version` succeeds).
bool gnuplot_available(const std::string& gnuplot, std::string* version);

}  // namespace ladrc::output

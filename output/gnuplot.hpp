#pragma once
// Running gnuplot: the one way the tool starts it (fork and exec, no shell, so that no file
// name is ever parsed as a command), for the report's figures and compare's convergence
// plot. A picture is written under a temporary name and renamed when gnuplot succeeded, so
// a failed run never leaves a half-drawn PNG behind.

#include <string>

namespace ladrc::output {

struct PlotRun {
  bool drawn = false;
  std::string message;  // why not, when not drawn (gnuplot missing, its error)
};

// Runs `gnuplot script` in `directory`, its stderr to `log_file` (discarded when empty); on
// success renames `temporary_png` to `final_png` (both relative to `directory`).
PlotRun run_gnuplot(const std::string& gnuplot, const std::string& directory, const std::string& script,
                    const std::string& temporary_png, const std::string& final_png, const std::string& log_file);

// Whether `gnuplot` can be started at all (exec of `gnuplot --version` succeeds).
bool gnuplot_available(const std::string& gnuplot, std::string* version);

}  // namespace ladrc::output

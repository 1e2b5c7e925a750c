#include "output/gnuplot.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <vector>

namespace ladrc::output {
namespace {

// Runs argv with stdout to `out_fd` (or /dev/null) and stderr to `err_path` (or /dev/null),
// in `directory` when not empty. Returns the exit status, or 127 if it could not start.
int run_child(const std::vector<std::string>& argv, const std::string& directory, int out_fd,
              const std::string& err_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    if (!directory.empty() && chdir(directory.c_str()) != 0) _exit(126);
    const int null_fd = open("/dev/null", O_RDWR);
    const int err_fd =
        err_path.empty() ? null_fd : open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
    dup2(out_fd >= 0 ? out_fd : null_fd, STDOUT_FILENO);
    dup2(err_fd >= 0 ? err_fd : null_fd, STDERR_FILENO);
    dup2(null_fd, STDIN_FILENO);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

PlotRun run_gnuplot(const std::string& gnuplot, const std::string& directory, const std::string& script,
                    const std::string& png, const std::string& log_file) {
  PlotRun run;
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path picture = fs::path(directory) / png;
  const std::string log_path = log_file.empty() ? std::string() : (fs::path(directory) / log_file).string();
  const int status = run_child({gnuplot, script}, directory, -1, log_path);
  if (status == 127) {
    run.message = "gnuplot could not be started as \"" + gnuplot + "\"";
  } else if (status != 0) {
    run.message =
        "gnuplot failed (exit " + std::to_string(status) + ")" + (log_file.empty() ? "" : ", see " + log_file);
  } else if (!fs::is_regular_file(fs::symlink_status(picture, error)) || fs::file_size(picture, error) == 0) {
    run.message = "gnuplot wrote no picture" + (log_file.empty() ? std::string() : ", see " + log_file);
  } else {
    run.drawn = true;
  }
  if (!run.drawn) fs::remove(picture, error);
  if (run.drawn && !log_path.empty()) fs::remove(log_path, error);
  return run;
}

bool gnuplot_available(const std::string& gnuplot, std::string* version) {
  int fds[2];
  if (pipe(fds) != 0) return false;
  const int status = run_child({gnuplot, "--version"}, "", fds[1], "");
  close(fds[1]);
  std::string text;
  char buffer[256];
  ssize_t n = 0;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (version) *version = text;
  return status == 0;
}

}  // namespace ladrc::output

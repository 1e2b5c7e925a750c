#pragma once
// Helpers shared by the tests: paths into the source tree, running the CLI and checking that
// it refuses bad input, validation messages, temp folders.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ladrc::testing {

inline std::string source_path(const std::string& relative) { return std::string(LADRC_SOURCE_DIR) + "/" + relative; }

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` in the shell, stderr with stdout (already shell-quoted where needed).
inline CommandResult run_shell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs the built ladrc-tune with `arguments` (already shell-quoted where needed).
inline CommandResult run_cli(const std::string& arguments) {
  return run_shell(std::string(LADRC_CLI_PATH) + " " + arguments);
}

// Runs ladrc-tune with `arguments` and checks what refused input gives: exit code 2 and
// `named` (the file, flag or JSON pointer at fault) in what it prints.
inline void expect_refused(const std::string& arguments, const std::string& named) {
  const CommandResult r = run_cli(arguments);
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << arguments << "\n" << r.output;
}

// Checks what a validate() returns: one message per name in `names`, in that order, each
// naming its field.
inline void expect_messages_name(const std::vector<std::string>& messages, const std::vector<std::string>& names) {
  ASSERT_EQ(messages.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_NE(messages[i].find(names[i]), std::string::npos) << messages[i];
}

// The column header of a trace CSV: its first line that is not a `#` line.
inline std::string trace_header(const std::string& text) {
  std::size_t begin = 0;
  while (begin < text.size() && text[begin] == '#') begin = text.find('\n', begin) + 1;
  return text.substr(begin, text.find('\n', begin) - begin);
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ladrc-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name)) << content;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

// Starts ladrc-tune with `arguments` behind `prefix` (a tracer such as strace, or nothing),
// its stdout and stderr to `log`; returns its pid at once, for a test that kills it mid-run.
inline pid_t start_cli(std::vector<std::string> prefix, const std::vector<std::string>& arguments,
                       const std::string& log) {
  prefix.push_back(LADRC_CLI_PATH);
  for (const std::string& a : arguments) prefix.push_back(a);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (std::string& w : prefix) argv.push_back(w.data());
    argv.push_back(nullptr);
    const int quiet = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(quiet, 1);
    dup2(quiet, 2);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes a job next to copies of the shipped scenarios, so that its relative scenario paths
// resolve as they do for configs/*.json; returns the job file's path.
inline std::string write_job_beside_shipped_scenarios(const TempDir& dir, const std::string& job_text) {
  std::filesystem::create_directories(dir.file("configs"));
  std::filesystem::copy(source_path("configs/scenarios"), dir.file("configs/scenarios"),
                        std::filesystem::copy_options::recursive | std::filesystem::copy_options::skip_existing);
  return dir.write("configs/job.json", job_text);
}

}  // namespace ladrc::testing

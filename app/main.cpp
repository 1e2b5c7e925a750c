// ladrc-tune: tunes cascaded LADRC flight controllers for a quadrotor (DESIGN.md).

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.hpp"
#include "cluster/launcher_env.hpp"
#include "config/input_error.hpp"
#include "config/json_reader.hpp"
#include "output/output_error.hpp"
#include "output/version.hpp"

namespace {

// Only `tune` spreads its work over MPI ranks (docs/distributed.md); any other command
// started as one of several ranks would run once per rank and write the same files.
void refuse_ranks_outside_tune(int argc, char** argv) {
  const std::optional<ladrc::cluster::LaunchedRank> launched = ladrc::cluster::launched_rank();
  if (!launched || (launched->rank == 0 && launched->size <= 1)) return;
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "tune") return;
  throw ladrc::config::InputError("started as rank " + std::to_string(launched->rank) + " by an MPI launcher (" +
                                  launched->launcher + "), but only `tune` runs on several ranks; run `" +
                                  (command.empty() ? std::string("ladrc-tune") : "ladrc-tune " + command) +
                                  "` as one process");
}

// A command-line error in the words of every other error (the prefix), with what to do next:
// the option or subcommand meant, when a typo is close to one, and where the list is.
std::string parse_error_message(CLI::App& root, const CLI::ParseError& error, int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  std::string text = std::string("ladrc-tune: error: ") + error.what();
  const CLI::App* sub = nullptr;
  std::vector<std::string> commands;
  for (const CLI::App* s : root.get_subcommands({})) {
    commands.push_back(s->get_name());
    if (s->get_name() == command) sub = s;
  }
  if (sub == nullptr) {
    if (!command.empty() && command[0] != '-') {
      if (const auto s = ladrc::config::did_you_mean(command, commands)) text += " (did you mean " + *s + "?)";
    }
    return text + "\nrun `ladrc-tune --help` for the subcommands\n";
  }
  std::vector<std::string> options;
  for (const CLI::Option* o : sub->get_options()) {
    for (const std::string& name : o->get_lnames()) options.push_back("--" + name);
  }
  for (int i = 2; i < argc; ++i) {
    std::string word = argv[i];
    if (word.rfind("--", 0) != 0 || word == "--") continue;
    word = word.substr(0, word.find('='));
    if (std::find(options.begin(), options.end(), word) != options.end()) continue;
    if (const auto s = ladrc::config::did_you_mean(word, options)) text += " (did you mean " + *s + "?)";
    break;
  }
  return text + "\nrun `ladrc-tune " + command + " --help` for its options\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ladrc::app;
  using namespace ladrc::config;  // InputError and the exit codes
  CLI::App root{"ladrc-tune: tune, fly and compare cascaded LADRC quadrotor controllers"};
  const std::string version =
      std::string("ladrc-tune ") + ladrc::output::kToolVersion + " (build " + ladrc::output::kBuildId + ")";
  root.set_version_flag("--version", version);
  root.require_subcommand(1);
  root.fallthrough(false);

  // A reader that goes away (`| head`, a FIFO output whose reader ends) makes a write fail
  // with EPIPE, reported like any write failure, instead of killing the run mid-output.
  std::signal(SIGPIPE, SIG_IGN);
  // Likewise a file-size limit (ulimit -f): the write fails with EFBIG, exit 1 naming the
  // file, instead of a core dump.
  std::signal(SIGXFSZ, SIG_IGN);

  int exit_code = kExitSuccess;
  add_simulate_command(root, exit_code);
  add_optimize_command(root, exit_code);
  add_tune_command(root, exit_code);
  add_validate_command(root, exit_code);
  add_compare_command(root, exit_code);
  add_report_command(root, exit_code);
  for (CLI::App* sub : root.get_subcommands({})) {
    sub->set_version_flag("--version", version);
  }

  try {
    refuse_ranks_outside_tune(argc, argv);
    root.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return root.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::cerr << parse_error_message(root, e, argc, argv);
    return kExitBadInput;  // every argument error is bad input, whatever CLI11 calls it
  } catch (const InputError& e) {
    std::cerr << "ladrc-tune: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ladrc::output::OutputError& e) {
    // The input was fine; the tool could not write what it computed (a full disk).
    std::cerr << "ladrc-tune: error: " << e.what() << "\n";
    return kExitInternalError;
  } catch (const std::exception& e) {
    std::cerr << "ladrc-tune: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return exit_code;
}

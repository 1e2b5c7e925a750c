#pragma once
// Subcommands of ladrc-tune. Each adds itself to the root app; when it runs, its callback
// stores the process exit code in `exit_code` and throws InputError for bad input.

#include <CLI/CLI.hpp>

namespace ladrc::app {

void add_simulate_command(CLI::App& root, int& exit_code);
void add_optimize_command(CLI::App& root, int& exit_code);
void add_tune_command(CLI::App& root, int& exit_code);
void add_validate_command(CLI::App& root, int& exit_code);
void add_compare_command(CLI::App& root, int& exit_code);
void add_report_command(CLI::App& root, int& exit_code);

}  // namespace ladrc::app

#pragma once
// The tuning history a report plots against iterations (Fig. 6): the `history.csv` that
// `ladrc-tune tune` writes (tuning/tune_outputs.cpp): stage, iteration, evaluations, best,
// mean, wall_seconds, one row per optimiser iteration.

#include <string>
#include <vector>

namespace ladrc::report {

struct HistoryRow {
  std::string stage;
  long long iteration = 0;
  long long evaluations = 0;
  double best = 0.0;  // best cost so far in the stage
  double mean = 0.0;  // mean cost of the iteration's swarm
};

// Throws InputError naming `source` and the line for a wrong header or a bad field.
std::vector<HistoryRow> parse_history_csv(const std::string& text, const std::string& source);
std::vector<HistoryRow> load_history_csv(const std::string& path);

}  // namespace ladrc::report

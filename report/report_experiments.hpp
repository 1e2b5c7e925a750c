#pragma once
// The section-4 experiments of the paper (Figures 6-13) as `ladrc-tune report` runs them:
// flies the experiment table's flights (report/report_experiment_table.hpp), draws each figure
// (one file per figure, report/report_fig*.cpp) and gathers the claims table computed from the
// same flights. No I/O here: app/report_command.cpp writes what this returns.

#include <string>
#include <vector>

#include "config/gains_file.hpp"
#include "report/report_claims.hpp"
#include "report/report_flight.hpp"
#include "report/report_history.hpp"
#include "report/report_plot.hpp"

namespace ladrc::report {

struct ReportInputs {
  const config::GainsFile* tuned = nullptr;    // the gains under test (hand-picked under loops it lacks)
  const config::GainsFile* initial = nullptr;  // "before optimisation" for Fig. 6: the job's initial gains
  std::string gains_argument;                  // how a reader names the tuned file on a command line
  std::vector<HistoryRow> history;             // empty: Fig. 6 has no cost-vs-iteration panel
  std::string history_source;                  // for the caption
  ScenarioSource scenarios{""};
};

struct FigureSection {
  Figure figure;
  std::string heading;   // "Figure 7: attitude rectangular-wave steps"
  std::string markdown;  // caption, the numbers of the figure, the commands
};

struct ReportContent {
  std::vector<FigureSection> figures;
  std::vector<ClaimRow> claims;
  std::vector<Flight> flights;
  std::string definitions_markdown;  // how every number in the claims table is measured
  std::string flights_markdown;      // one row per flight: metrics and the simulate command
  std::string warnings_markdown;     // what a reader must know before trusting the gains; may be empty
};

// Flies every flight (about 30, well under a second) and builds figures and claims.
// Throws InputError for bad scenarios or gains.
ReportContent build_report(const ReportInputs& inputs);

// The stems of every figure build_report draws (data/<stem>.dat, plots/<stem>.gp, <stem>.png),
// known before any flight is flown.
std::vector<std::string> figure_stems();

}  // namespace ladrc::report

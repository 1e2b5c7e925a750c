#pragma once
// The section-4 experiments of the paper (Figures 6-13) as `ladrc-tune report` runs them:
// which flights, which figure each becomes, and the claims table computed from the same
// flights. No I/O here: app/report_command.cpp writes what this returns.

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

// The "true" total disturbance of the yaw loop, in the ESO's model ddpsi = f + b0 u:
// f_true(k) = (dpsi(k+1) - dpsi(k)) / Ts - b0 u(k), from the true states of the trace (the
// mean yaw acceleration over period k, exact for the held input) and the command u(k) the
// loop issued (Uc4). One value per period; the last period has none (NaN).
std::vector<double> true_total_disturbance(const std::vector<double>& rate, const std::vector<double>& command,
                                           double b0, double ts);

// What an exact ESO with all poles at w0 reports of a total disturbance f: f through
// w0^3/(s + w0)^3 (the observer's transfer from f to z_{n+1}), discretised with the ZOH
// pole exp(-w0 Ts) and one period late (z(k) has seen the period ending at k). NaNs in f
// hold the last value.
std::vector<double> observer_view(const std::vector<double>& f, double w0, double ts);

}  // namespace ladrc::report

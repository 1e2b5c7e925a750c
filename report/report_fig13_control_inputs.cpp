// Figure 13: the commands U1..U4 sent to the mixer on the faulty ellipse, LADRC + TDC beside
// PID. The paper states no property of them, so its claim row is "not tested".

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;

constexpr Experiment kExperiment = Experiment::kEllipseFault;
constexpr Variant kColumns[2] = {kLadrcTdc, kPid};  // the figure's two columns
constexpr const char* kCommands[4] = {"U1", "U2", "U3", "U4"};
constexpr const char* kLabels[4] = {"thrust U1 [N]", "roll torque U2 [N m]", "pitch torque U3 [N m]",
                                    "yaw torque U4 [N m]"};
constexpr double kSteadyFrom = 10.0;  // [s] the spread of a command is measured from here to the fault

std::vector<Panel> panels(const FlightBook& book) {
  const double fault = experiment_spec(kExperiment).onset;
  std::vector<Panel> out;
  for (int col = 0; col < 2; ++col) {
    const Flight& f = book.get({kExperiment, kColumns[col]});
    for (int k = 0; k < 4; ++k) {
      Panel p{.title = std::string(col == 0 ? "(a) LADRC + TDC: " : "(b) PID: ") + kCommands[k],
              .xlabel = k == 3 ? "t [s]" : "",
              .ylabel = kLabels[k],
              .row = k,
              .column = col,
              .vertical_markers = {fault}};
      p.series.push_back(line("", f.column("t"), f.column(kCommands[k]), variant_colour(kColumns[col]), 1, 1.0));
      // Same vertical range in both columns, so that the comparison is honest.
      double lo = INFINITY, hi = -INFINITY;
      for (Variant v : kColumns) {
        for (double u : book.get({kExperiment, v}).column(kCommands[k])) {
          lo = std::min(lo, u);
          hi = std::max(hi, u);
        }
      }
      const double pad = 0.05 * (hi - lo + 1e-9);
      p.ymin = lo - pad;
      p.ymax = hi + pad;
      out.push_back(p);
    }
  }
  return out;
}

// Spread of a command in the steady part before the fault: mostly noise.
double steady_spread(const std::vector<double>& t, const std::vector<double>& u, double fault) {
  double mean = 0.0, sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= kSteadyFrom && t[i] < fault) mean += u[i], ++n;
  }
  mean /= std::max(n, 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= kSteadyFrom && t[i] < fault) sq += (u[i] - mean) * (u[i] - mean);
  }
  return std::sqrt(sq / std::max(n, 1));
}

// One row per column: the label, sd U1..U4, the saturated share, the effort.
std::vector<std::vector<std::string>> table_rows(const FlightBook& book) {
  const double fault = experiment_spec(kExperiment).onset;
  std::vector<std::vector<std::string>> rows;
  for (Variant v : kColumns) {
    const Flight& f = book.get({kExperiment, v});
    const std::vector<double> t = f.column("t");
    std::vector<std::string> r = {variant_label(v)};
    for (const char* u : kCommands) r.push_back(cell(steady_spread(t, f.column(u), fault), 3));
    r.push_back(pct(100 * f.metrics.saturation_fraction));
    r.push_back(cell(f.metrics.effort, 3));
    rows.push_back(r);
  }
  return rows;
}

std::string text(const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream md;
  md << "The commands U1..U4 sent to the mixer (the fault processor's U_A for LADRC + TDC), as in the trace columns "
        "U1..U4. The standard deviations over [10, 20) s, before the fault, show how much of the measurement noise "
        "reaches the actuators.\n\n";
  md << markdown_table(
      {"controller", "sd U1 [N]", "sd U2 [N m]", "sd U3 [N m]", "sd U4 [N m]", "saturated periods", "effort [s]"},
      rows);
  md << "\n";
  return md.str();
}

ClaimRow claim(const std::vector<std::vector<std::string>>& rows) {
  return {.figure = "Fig. 13",
          .claim = "the control inputs (shown, no number given)",
          .paper = "curves only",
          .ladrc_tdc = "sd U1 " + rows[0][1] + " N, saturated " + rows[0][5],
          .ladrc = "-",
          .pid = "sd U1 " + rows[1][1] + " N, saturated " + rows[1][5],
          .verdict = Verdict::kNotTested,
          .rule = "nothing to test: the paper states no property of the inputs",
          .note =
              "Shown for inspection; the TDC passes thrust noise of about m·sigma_dz/tau to U1 "
              "(docs/fault_tolerance.md)."};
}

}  // namespace

FigureContent figure13_control_inputs(const FlightBook& book, const ReportInputs&) {
  const std::vector<std::vector<std::string>> rows = table_rows(book);
  return {panels(book), text(rows), {claim(rows)}};
}

}  // namespace ladrc::report

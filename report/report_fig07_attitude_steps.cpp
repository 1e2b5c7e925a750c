// Figure 7: 0.2 rad rectangular pulses on yaw, roll and pitch in attitude mode; the claims
// on each axis's overshoot (the paper's numbers) and on the coupling between the axes.

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;
using simulation::Channel;

constexpr Experiment kExperiment = Experiment::kAttitudeSteps;

// The axes in the order of the pulses (and, we read, of the paper's "respectively").
constexpr Channel kAxes[3] = {Channel::kPsi, Channel::kPhi, Channel::kTheta};
constexpr const char* kAxisNames[3] = {"yaw ψ", "roll φ", "pitch θ"};
constexpr const char* kAxisColumns[3] = {"psi", "phi", "theta"};
constexpr double kPaperOvershoot[3] = {10.02, 7.56, 7.48};  // [%], the paper's text

struct Measured {
  PerVariant<std::array<double, 3>> overshoot;  // [%] per axis: the worst of the pulse's two edges
  // Per axis: the largest error while its own reference has been still for the quiet time,
  // i.e. what the other axes' pulses push into it.
  PerVariant<std::array<double, 3>> coupling;
  double worst_coupling(Variant v) const { return std::max({coupling[v][0], coupling[v][1], coupling[v][2]}); }
};

Measured measure(const FlightBook& book) {
  Measured m;
  for (Variant v : kVariants) {
    const Flight& f = book.get({kExperiment, v});
    const std::vector<double> t = f.column("t");
    for (int k = 0; k < 3; ++k) {
      m.overshoot[v][k] = channel(f, kAxes[k]).overshoot_percent;
      m.coupling[v][k] = quiet_error(t, f.column(std::string(kAxisColumns[k]) + "_ref"), f.column(kAxisColumns[k]),
                                     kThresholds.quiet_time);
    }
  }
  return m;
}

std::vector<Panel> panels(const FlightBook& book) {
  Panel a = attitude_panel(book.get({kExperiment, kLadrcTdc}), "(a) LADRC + TDC (dashed: references)", false);
  a.ymin = -0.08;
  a.ymax = 0.3;
  Panel b = attitude_panel(book.get({kExperiment, kPid}), "(b) PID (dashed: references)", false);
  b.column = 1;
  b.ymin = a.ymin;
  b.ymax = a.ymax;
  return {a, b};
}

std::string text(const Measured& m, const FlightBook& book, const ReportInputs& in) {
  std::vector<std::vector<std::string>> rows;
  for (int k = 0; k < 3; ++k) {
    rows.push_back({kAxisNames[k], pct(kPaperOvershoot[k]), pct(m.overshoot[kLadrcTdc][k]), pct(m.overshoot[kLadrc][k]),
                    pct(m.overshoot[kPid][k]), cell(1000 * m.coupling[kLadrcTdc][k], 3),
                    cell(1000 * m.coupling[kLadrc][k], 3), cell(1000 * m.coupling[kPid][k], 3)});
  }
  std::ostringstream md;
  md << "Attitude mode (`paper_attitude_steps.json`): the angle loops follow the references directly, x and y are "
        "not controlled. Overshoot is the worst of each pulse's two edges (rollout metrics, `simulate` prints the "
        "same); coupling is the largest error of an axis while its own reference has been still for at least "
     << kThresholds.quiet_time << " s, i.e. what the other axes' pulses push into it (plus noise: none here).\n\n";
  md << markdown_table({"axis", "paper overshoot", "LADRC + TDC", "LADRC", "PID", "coupling LADRC+TDC [mrad]",
                        "coupling LADRC [mrad]", "coupling PID [mrad]"},
                       rows);
  md << "\n" << commands_block(book, kExperiment, in.gains_argument);
  return md.str();
}

ClaimRow overshoot_claim(const Measured& m, int k) {
  const double ours = m.overshoot[kLadrcTdc][k];
  const double diff = ours - kPaperOvershoot[k];
  return with_ours(
      {.figure = "Fig. 7",
       .claim = std::string(kAxisNames[k]) + " overshoot on the rectangular wave (the paper lists 10.02, 7.56, 7.48 % "
                                             "'respectively'; we read yaw, roll, pitch, the order of the steps)",
       .paper = cell(kPaperOvershoot[k], 4) + " %",
       .verdict = matches_or_below(ours, kPaperOvershoot[k], kThresholds.overshoot_tolerance_pp),
       .rule = "reproduced if within ±" + cell(kThresholds.overshoot_tolerance_pp) +
               " pp of the paper; partly if lower (the 'small overshoot' holds, the number does not)",
       .note = "ours " + cell(std::fabs(diff), 3) + " pp " + (diff < 0 ? "below" : "above") +
               " the paper. The paper gives neither its pulse amplitude nor usable gains (Table 3 lost rows); "
               "our gains minimise the paper job's cost (IAE plus saturation, smoothness and tilt terms, docs/jobs.md) "
               "on our 0.2 rad pulses, with no overshoot term, so the overshoot is "
               "whatever that optimum has."},
      [&](Variant v) { return pct(m.overshoot[v][k]); });
}

ClaimRow coupling_claim(const Measured& m) {
  const double pulse = experiment_spec(kExperiment).step;
  const double tdc = m.worst_coupling(kLadrcTdc), pid = m.worst_coupling(kPid);
  const bool small = tdc <= kThresholds.coupling_fraction * pulse;
  const bool better = tdc < pid;
  return {.figure = "Fig. 7",
          .claim = "when one angle changes there is almost no effect on the others, unlike PID",
          .paper = "curves only",
          .ladrc_tdc = "max " + cell(1000 * tdc, 3) + " mrad (" + pct(100 * tdc / pulse) + " of the pulse)",
          .ladrc = "max " + cell(1000 * m.worst_coupling(kLadrc), 3) + " mrad",
          .pid = "max " + cell(1000 * pid, 3) + " mrad (" + pct(100 * pid / pulse) + ")",
          .verdict = both_or_one(small, better),
          .rule = "reproduced if the worst off-axis error is below " + pct(100 * kThresholds.coupling_fraction) +
                  " of the " + cell(pulse) + " rad pulse and below PID's",
          .note = better ? "LADRC's coupling is " + cell(pid / std::max(tdc, 1e-12), 3) + " times smaller than PID's."
                         : "PID couples less than LADRC here; the paper's claim does not hold for our gains."};
}

}  // namespace

FigureContent figure07_attitude_steps(const FlightBook& book, const ReportInputs& in) {
  const Measured m = measure(book);
  return {panels(book),
          text(m, book, in),
          {overshoot_claim(m, 0), overshoot_claim(m, 1), overshoot_claim(m, 2), coupling_claim(m)}};
}

}  // namespace ladrc::report

// Figure 8: from rest to hover at (2, -2, 1) m under 5 % measurement noise; the claim of a
// fast, small-overshoot, noise-robust response, better than PID.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;
using simulation::Channel;

constexpr Experiment kExperiment = Experiment::kHoverNoise;
constexpr double kHoverFrom = 10.0;  // [s] the hover error is measured from here to the end

struct Measured {
  PerVariant<double> worst_overshoot;  // [%] the largest of x, y, z
  PerVariant<double> hover_rms;        // [m] RMS |r - p| from kHoverFrom on
  PerVariant<std::vector<std::string>> row;
};

Measured measure(const FlightBook& book) {
  Measured m;
  for (Variant v : kVariants) {
    const Flight& f = book.get({kExperiment, v});
    std::string per_axis, settle_axis;
    for (Channel ch : {Channel::kX, Channel::kY, Channel::kZ}) {
      const simulation::ChannelMetrics& c = channel(f, ch);
      m.worst_overshoot[v] = std::max(m.worst_overshoot[v], c.overshoot_percent);
      per_axis += (per_axis.empty() ? "" : " / ") + cell(c.overshoot_percent, 3);
      settle_axis +=
          (settle_axis.empty() ? "" : " / ") + (c.settled ? cell(c.settling_time, 3) : std::string("unsettled"));
    }
    m.hover_rms[v] = rms_from(f.column("t"), position_error(f), kHoverFrom);
    m.row[v] = {variant_label(v), per_axis, settle_axis, mm(m.hover_rms[v]), cell(total_iae(f), 4)};
  }
  return m;
}

std::vector<Panel> panels(const FlightBook& book) {
  Panel a = position_panel(book.get({kExperiment, kLadrcTdc}), "(a) LADRC + TDC (dashed: references)");
  Panel b = position_panel(book.get({kExperiment, kPid}), "(b) PID (dashed: references)");
  b.column = 1;
  a.ymin = b.ymin = -2.6;
  a.ymax = b.ymax = 2.6;
  return {a, b};
}

std::string text(const Measured& m, const FlightBook& book, const ReportInputs& in) {
  std::ostringstream md;
  md << "`paper_hover_noise.json`: noise sigma 0.1 m on x and y (5 % of the 2 m step), 0.05 m on z, 0.05 m/s on the "
        "velocities, 0.005 rad on the angles (docs/scenarios.md). The curves are the true positions; settling uses a "
        "2 % band of the step, which the noise alone may keep a flight from entering.\n\n";
  md << markdown_table(
      {"controller", "overshoot x / y / z [%]", "settling x / y / z [s]", "RMS |r - p| over [10, 20] s", "IAE x+y+z+ψ"},
      {m.row[kLadrcTdc], m.row[kLadrc], m.row[kPid]});
  md << "\n" << commands_block(book, kExperiment, in.gains_argument);
  return md.str();
}

ClaimRow claim(const Measured& m) {
  const bool less_overshoot = m.worst_overshoot[kLadrcTdc] <= m.worst_overshoot[kPid];
  const bool less_noise = m.hover_rms[kLadrcTdc] <= m.hover_rms[kPid];
  return with_ours(
      {.figure = "Fig. 8",
       .claim = "hover with noise: fast response, small overshoot, robust to the noise (better than PID)",
       .paper = "curves only",
       .verdict = both_or_one(less_overshoot, less_noise),
       .rule = "reproduced if LADRC + TDC has no more overshoot and no larger hover error under noise than PID",
       .note = std::string(less_overshoot ? "" : "PID overshoots less. ") +
               (less_noise ? "" : "PID holds the hover closer under noise. ") +
               "The noise scales are our choice (the paper gives none); the TDC adds thrust noise "
               "(docs/fault_tolerance.md)."},
      [&](Variant v) { return "overshoot ≤ " + pct(m.worst_overshoot[v]) + ", hover RMS " + mm(m.hover_rms[v]); });
}

}  // namespace

FigureContent figure08_hover_noise(const FlightBook& book, const ReportInputs& in) {
  const Measured m = measure(book);
  return {panels(book), text(m, book, in), {claim(m)}};
}

}  // namespace ladrc::report

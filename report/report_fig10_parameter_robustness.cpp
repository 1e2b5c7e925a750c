// Figure 10: the yaw step on the nominal plant, with mass +30 % and with inertia -30 %, the
// controllers keeping the nominal model; the claims that the varied curves coincide with
// the nominal one.

#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;

// The nominal plant first, then the two variations the claims are about.
constexpr Experiment kPlants[3] = {Experiment::kYawNominal, Experiment::kMassPlus30, Experiment::kInertiaMinus30};
constexpr const char* kPlantLabels[3] = {"nominal", "mass +30 %", "inertia -30 %"};
constexpr const char* kPlantColours[3] = {colour::kBlack, colour::kOrange, "#7b3fb5"};
constexpr double kEnd = 10.0;  // [s] the end of the flights

struct Measured {
  double step = 0.0;                       // [rad] the yaw step
  PerVariant<std::array<double, 2>> diff;  // max |ψ_varied - ψ_nominal| [rad]: mass, inertia
  double fraction(Variant v, int k) const { return 100 * diff[v][k] / step; }  // [%] of the step
};

Measured measure(const FlightBook& book) {
  Measured m;
  m.step = experiment_spec(Experiment::kYawNominal).step;
  for (Variant v : kVariants) {
    const Flight& nominal = book.get({kPlants[0], v});
    for (int k = 1; k < 3; ++k) {
      m.diff[v][k - 1] = max_abs_difference(book.get({kPlants[k], v}).column("psi"), nominal.column("psi"));
    }
  }
  return m;
}

Panel yaw_panel(const FlightBook& book, Variant v, const std::string& title, int column) {
  Panel p{.title = title,
          .xlabel = "t [s]",
          .ylabel = "yaw ψ [rad]",
          .column = column,
          .ymin = -0.05,
          .ymax = 0.7,
          .key = "bottom right"};
  const Flight& nominal = book.get({kPlants[0], v});
  p.series.push_back(reference("reference ψ_ref", nominal.column("t"), nominal.column("psi_ref"), colour::kGrey));
  for (int k = 0; k < 3; ++k) {
    const Flight& f = book.get({kPlants[k], v});
    p.series.push_back(line(kPlantLabels[k], f.column("t"), f.column("psi"), kPlantColours[k], 1, k == 0 ? 2.6 : 1.5));
  }
  return p;
}

// ψ_varied - ψ_nominal of every variant; the inertia curves thinner than the mass ones (the
// legend says which is which).
Panel difference_panel(const FlightBook& book, double step) {
  const double band = kThresholds.coincide_fraction * step;
  Panel c{.title = "(c) difference from the nominal plant's yaw, ψ_varied - ψ_nominal (dotted: ±" +
                   cell(100 * kThresholds.coincide_fraction) + " % of the step)",
          .xlabel = "t [s]",
          .ylabel = "Δψ [rad]",
          .row = 1,
          .column_span = 2};
  for (Variant v : kVariants) {
    const Flight& nominal = book.get({kPlants[0], v});
    for (int k = 1; k < 3; ++k) {
      const Flight& f = book.get({kPlants[k], v});
      c.series.push_back(line(std::string(variant_label(v)) + ", " + kPlantLabels[k], f.column("t"),
                              minus(f.column("psi"), nominal.column("psi")), variant_colour(v), 1, k == 1 ? 1.8 : 1.1));
    }
  }
  c.series.push_back(hline("±" + cell(100 * kThresholds.coincide_fraction) + " % of the step", 0.0, kEnd, band));
  c.series.push_back(hline("", 0.0, kEnd, -band));
  return c;
}

std::string text(const Measured& m, const FlightBook& book, const ReportInputs& in) {
  std::vector<std::vector<std::string>> rows;
  for (Variant v : kVariants) {
    rows.push_back({variant_label(v), cell(m.diff[v][0], 3) + " (" + pct(m.fraction(v, 0)) + ")",
                    cell(m.diff[v][1], 3) + " (" + pct(m.fraction(v, 1)) + ")"});
  }
  std::ostringstream md;
  md << "`paper_mass_plus30.json` and `paper_inertia_minus30.json` change the true plant only; the nominal curve is "
        "the "
        "same file with `plant_variation` removed. \"Coincide\" is measured as the largest |ψ_varied - ψ_nominal| over "
        "the flight, in rad and as a fraction of the 0.5 rad step. With the TDC on, the processor also cancels the "
        "model mismatch (docs/fault_tolerance.md), so panel (a) is expected to coincide more closely than plain "
        "LADRC.\n\n";
  md << markdown_table({"controller", "max |Δψ|, mass +30 % [rad]", "max |Δψ|, inertia -30 % [rad]"}, rows);
  md << "\n"
     << commands_block(book, {{kPlants[1], kLadrcTdc}, {kPlants[2], kLadrcTdc}, {kPlants[0], kLadrcTdc}},
                       in.gains_argument);
  return md.str();
}

// Claim k: 0 the mass, 1 the inertia.
ClaimRow claim(const Measured& m, int k, const FlightBook& book, const ReportInputs& in) {
  const Thresholds& th = kThresholds;
  const bool tdc_ok = m.diff[kLadrcTdc][k] <= th.coincide_fraction * m.step;
  const bool plain_ok = m.diff[kLadrc][k] <= th.coincide_fraction * m.step;
  ClaimRow c = with_ours(
      {.figure = "Fig. 10",
       .claim = std::string("with the ") + kPlantLabels[k + 1] +
                " and unchanged gains the yaw curve coincides with the nominal one",
       .paper = "'basically coincide'",
       .verdict = at_most(m.diff[kLadrcTdc][k], th.coincide_fraction * m.step,
                          (th.coincide_partly_fraction - th.coincide_fraction) * m.step),
       .rule = "reproduced if max |Δψ| ≤ " + cell(100 * th.coincide_fraction) + " % of the " + cell(m.step) +
               " rad step; partly if ≤ " + cell(100 * th.coincide_partly_fraction) + " %"},
      [&](Variant v) { return "max |Δψ| " + cell(m.diff[v][k], 3) + " rad (" + pct(m.fraction(v, k)) + ")"; });
  c.note = tdc_ok && !plain_ok ? "Plain LADRC differs by " + pct(m.fraction(kLadrc, k)) +
                                     " of the step: the TDC, not the ESO alone, makes the curves coincide. "
           : tdc_ok ? std::string("Plain LADRC coincides as well: the ESO alone absorbs the variation. ")
                    : "Neither LADRC variant coincides (the difference is " + pct(m.fraction(kLadrcTdc, k)) +
                          " of the step with TDC, " + pct(m.fraction(kLadrc, k)) + " without) and PID differs less (" +
                          pct(m.fraction(kPid, k)) + "). ";
  const Flight& nominal = book.get({kPlants[0], kLadrcTdc});
  const Flight& varied = book.get({kPlants[k + 1], kLadrcTdc});
  c.note +=
      std::string("The differences sit in the first second of the step (panel c), where the tuned yaw loop (wc ") +
      cell(in.tuned->ladrc[control::loop_index(control::Loop::kPsi)].wc, 3) + " rad/s) acts hardest " +
      "(saturated periods with TDC: nominal " + pct(100 * nominal.metrics.saturation_fraction) + ", varied " +
      pct(100 * varied.metrics.saturation_fraction) + "). ";
  c.note += k == 0 ? "Mass enters yaw only through the rotor limits: a heavier aircraft hovers at faster rotors, "
                     "leaving less yaw-torque authority below w_max."
                   : "Inertia -30 % makes the true yaw gain 1/Jz 43 % larger than the controller assumes, and the "
                     "tuned b0 already differs from the nominal 1/Jz.";
  return c;
}

}  // namespace

FigureContent figure10_parameter_robustness(const FlightBook& book, const ReportInputs& in) {
  const Measured m = measure(book);
  return {{yaw_panel(book, kLadrcTdc, "(a) LADRC + TDC", 0), yaw_panel(book, kPid, "(b) PID", 1),
           difference_panel(book, m.step)},
          text(m, book, in),
          {claim(m, 0, book, in), claim(m, 1, book, in)}};
}

}  // namespace ladrc::report

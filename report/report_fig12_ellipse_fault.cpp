// Figure 12: the ellipse (4.1) at 10 m with rotor 1 at 80 % from 20 s, with and without
// fault tolerance (and PID); the claim that the TDC keeps the tracking accurate despite the
// fault, better than without.

#include <algorithm>
#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;

constexpr Experiment kExperiment = Experiment::kEllipseFault;

// The paper's Fig. 12 names plain LADRC by what it lacks.
std::string name(Variant v) { return v == kLadrc ? "LADRC without fault tolerance" : variant_label(v); }

struct Measured {
  PerVariant<double> peak;       // [m] the largest fault-induced deviation after the fault
  PerVariant<double> rms_dev;    // [m] its RMS after the fault
  PerVariant<double> rms_track;  // [m] RMS |r - p| after the fault
};

Measured measure(const FlightBook& book) {
  const double fault = experiment_spec(kExperiment).onset;
  Measured m;
  for (Variant v : kVariants) {
    const Flight& faulty = book.get({kExperiment, v});
    const std::vector<double> t = faulty.column("t");
    const std::vector<double> d = fault_deviation(faulty, book.get({kExperiment, v, Twin::kHealthy}));
    m.peak[v] = recovery_after(t, d, fault, kThresholds.fault_threshold).peak;
    m.rms_dev[v] = rms_from(t, d, fault);
    m.rms_track[v] = rms_from(t, position_error(faulty), fault);
  }
  return m;
}

std::vector<Panel> panels(const FlightBook& book) {
  const double fault = experiment_spec(kExperiment).onset;
  const Flight& tdc = book.get({kExperiment, kLadrcTdc});
  Panel a{.title = "(a) flight path, x-y plane (dashed: the reference ellipse)",
          .xlabel = "x [m]",
          .ylabel = "y [m]",
          .equal_axes = true,
          .key = "center center"};
  a.series.push_back(reference("reference", tdc.column("x_ref"), tdc.column("y_ref")));
  Panel b{.title = "(b) tracking error |r - p| (dashed: the fault)",
          .xlabel = "t [s]",
          .ylabel = "|r - p| [m]",
          .column = 1,
          .key = "top right",
          .vertical_markers = {fault}};
  Panel c{.title = "(c) fault-induced deviation |p_faulty - p_healthy| (same noise, fault removed)",
          .xlabel = "t [s]",
          .ylabel = "deviation [mm] (log scale)",
          .row = 1,
          .column_span = 2,
          .log_y = true,
          .xmin = 15.0,
          .xmax = 40.0,
          .ymin = 0.1,
          .ymax = 1000.0,
          .vertical_markers = {fault}};
  for (Variant v : kDrawOrder) {
    const Flight& faulty = book.get({kExperiment, v});
    const std::vector<double> t = faulty.column("t");
    const std::vector<double> d = fault_deviation(faulty, book.get({kExperiment, v, Twin::kHealthy}));
    a.series.push_back(line(name(v), faulty.column("x"), faulty.column("y"), variant_colour(v), 1, 1.3));
    b.series.push_back(line(name(v), t, position_error(faulty), variant_colour(v)));
    c.series.push_back(line(name(v), t, scaled(d, 1000.0), variant_colour(v)));
  }
  return {a, b, c};
}

std::string text(const Measured& m, const FlightBook& book, const ReportInputs& in) {
  std::vector<std::vector<std::string>> rows;
  for (Variant v : kVariants) rows.push_back({name(v), cell(m.rms_track[v], 3), mm(m.peak[v]), mm(m.rms_dev[v])});
  std::ostringstream md;
  md << "`paper_ellipse_fault.json`. The paper's Fig. 12 compares LADRC with fault tolerance (blue) and without "
        "(green); PID is added in red. Panel (b) is the whole tracking error (mostly the position loops' lag on a "
        "6 m/s path), panel (c) what the fault adds to it.\n\n";
  md << markdown_table(
      {"controller", "RMS |r - p| after the fault [m]", "peak fault-induced deviation", "RMS fault-induced deviation"},
      rows);
  md << "\n" << commands_block(book, kExperiment, in.gains_argument);
  return md.str();
}

ClaimRow claim(const Measured& m) {
  const double ratio = kThresholds.tracking_ratio;
  const bool smaller = m.peak[kLadrcTdc] < m.peak[kLadrc];
  const bool not_worse = m.rms_track[kLadrcTdc] <= m.rms_track[kLadrc] * ratio;
  return with_ours(
      {.figure = "Fig. 12",
       .claim = "with fault tolerance the ellipse is tracked accurately despite the fault, better than without",
       .paper = "curves only",
       .verdict = both_or_one(smaller, not_worse),
       .rule = "reproduced if the TDC shrinks the fault-induced deviation and the tracking error after the fault is no "
               "worse (within " +
               cell(100 * (ratio - 1.0)) + " %) than without it",
       .note = (smaller ? "The TDC divides the fault's peak effect by " +
                              cell(m.peak[kLadrc] / std::max(m.peak[kLadrcTdc], 1e-12), 3) + "; "
                        : "The TDC does not shrink the fault's effect here (peak " + mm(m.peak[kLadrcTdc]) + " with, " +
                              mm(m.peak[kLadrc]) +
                              " without): with rotors saturated most of the time (see 'Read this first') it has no "
                              "authority left to cancel the deficit. ") +
               "The total tracking error is dominated by the position loops' lag, which the TDC does not change, so "
               "the two paths look alike at the scale of the ellipse: the fault's effect is millimetres."},
      [&](Variant v) { return "RMS error " + cell(m.rms_track[v], 3) + " m; fault adds ≤ " + mm(m.peak[v]); });
}

}  // namespace

FigureContent figure12_ellipse_fault(const FlightBook& book, const ReportInputs& in) {
  const Measured m = measure(book);
  return {panels(book), text(m, book, in), {claim(m)}};
}

}  // namespace ladrc::report

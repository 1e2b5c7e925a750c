// Figure 9: a yaw disturbance pulse under 5 % yaw noise, and the yaw ESO's estimate of the
// total disturbance beside the true one; the claims on recovery time, peak error, LADRC
// against PID, and the LESO's estimate.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/report_figure_kit.hpp"
#include "report/report_total_disturbance.hpp"

namespace ladrc::report {
namespace {

using enum Variant;

constexpr Experiment kExperiment = Experiment::kDisturbance;
constexpr double kEnd = 15.0;       // [s] the end of the flight
constexpr double kBandFrom = 5.0;   // [s] the noise band is measured from here to the onset
constexpr double kEsoBefore = 0.5;  // [s] the ESO comparison starts this long before the onset
constexpr double kEsoAfter = 2.0;   // [s] and ends this long after it

// The yaw ESO of the gains under test, and the two views of the true disturbance it estimates.
struct YawObserver {
  double b0, w0, ts;
  std::vector<double> f_true(const Flight& f) const {
    return true_total_disturbance(f.column("dpsi"), f.column("Uc4"), b0, ts);
  }
  // What an exact observer with these poles would report: f_true through w0^3/(s+w0)^3.
  std::vector<double> f_seen(const Flight& f) const { return observer_view(f_true(f), w0, ts); }
};

YawObserver yaw_observer(const Flight& f, const ReportInputs& in) {
  const auto& gains = in.tuned->ladrc[control::loop_index(control::Loop::kPsi)];
  return {gains.b0, gains.w0, f.plant.sample_time};
}

struct Measured {
  PerVariant<double> band;  // [rad] the error the noise alone causes before the onset
  PerVariant<RecoveryFigure> recovery;
  PerVariant<double> eso_rms, eso_raw_rms;  // RMS(z3 - f_seen), RMS(z3 - f_true) [rad/s²]; LADRC variants only
};

// RMS of z3 - f over [onset - kEsoBefore, onset + kEsoAfter), on the time axis `t`.
double eso_error(const std::vector<double>& t, const std::vector<double>& z3, const std::vector<double>& f,
                 double onset) {
  std::vector<double> diff;
  for (std::size_t k = 0; k < z3.size() && k < f.size(); ++k) {
    if (t[k] >= onset - kEsoBefore && t[k] < onset + kEsoAfter && std::isfinite(f[k])) diff.push_back(z3[k] - f[k]);
  }
  double sq = 0.0;
  for (double d : diff) sq += d * d;
  return diff.empty() ? NAN : std::sqrt(sq / static_cast<double>(diff.size()));
}

Measured measure(const FlightBook& book, const YawObserver& eso) {
  const ExperimentSpec& e = experiment_spec(kExperiment);
  Measured m;
  // Band: the largest error over [kBandFrom, onset), at least a fraction of the step;
  // recovery: back within that band for good.
  for (Variant v : kVariants) {
    const Flight& f = book.get({kExperiment, v});
    const std::vector<double> t = f.column("t");
    const std::vector<double> error = minus(f.column("psi_ref"), f.column("psi"));
    m.band[v] = std::max(kThresholds.noise_band_floor * e.step, max_abs_in_window(t, error, kBandFrom, e.onset));
    m.recovery[v] = recovery_after(t, error, e.onset, m.band[v]);
  }
  const std::vector<double> t = book.get({kExperiment, kLadrcTdc}).column("t");
  for (Variant v : {kLadrcTdc, kLadrc}) {
    const Flight& f = book.get({kExperiment, v});
    m.eso_rms[v] = eso_error(t, f.column("f_psi"), eso.f_seen(f), e.onset);
    m.eso_raw_rms[v] = eso_error(t, f.column("f_psi"), eso.f_true(f), e.onset);
  }
  return m;
}

std::vector<Panel> panels(const FlightBook& book, const YawObserver& eso) {
  const double onset = experiment_spec(kExperiment).onset;
  const Flight& tdc = book.get({kExperiment, kLadrcTdc});
  const Flight& plain = book.get({kExperiment, kLadrc});
  const std::vector<double> t = tdc.column("t");
  Panel a{.title = "(a) yaw (true state)",
          .xlabel = "t [s]",
          .ylabel = "yaw ψ [rad]",
          .ymin = -0.05,
          .ymax = 0.75,
          .key = "bottom right",
          .vertical_markers = {onset}};
  a.series.push_back(reference("reference ψ_ref", t, tdc.column("psi_ref")));
  const double bound = kThresholds.peak_bound;
  Panel b{.title = "(b) yaw error ψ_ref - ψ (dotted: ±" + cell(bound) + " rad; dashed: onset, onset + " +
                   cell(kThresholds.recovery_bound) + " s)",
          .xlabel = "t [s]",
          .ylabel = "yaw error [rad]",
          .column = 1,
          .xmin = 6.0,
          .xmax = kEnd,
          .vertical_markers = {onset, onset + kThresholds.recovery_bound}};
  for (Variant v : kDrawOrder) {
    const Flight& f = book.get({kExperiment, v});
    a.series.push_back(line(variant_label(v), f.column("t"), f.column("psi"), variant_colour(v)));
    b.series.push_back(
        line(variant_label(v), f.column("t"), minus(f.column("psi_ref"), f.column("psi")), variant_colour(v)));
  }
  b.series.push_back(hline("±" + cell(bound) + " rad (the paper's bound)", 6.0, kEnd, bound));
  b.series.push_back(hline("", 6.0, kEnd, -bound));
  // The ESO panel: the yaw observer's z3 beside the true total disturbance of its model.
  Panel c{.title =
              "(c) yaw total disturbance f of the ESO's model ψ'' = f + b0·u: estimate z3 (solid), true f seen "
              "through the observer's poles (dashed)",
          .xlabel = "t [s]",
          .ylabel = "f [rad/s²]",
          .row = 1,
          .column_span = 2,
          .xmin = 6.0,
          .xmax = 12.0,
          .vertical_markers = {onset, onset + 0.5}};
  c.series.push_back(
      line("ESO estimate z3, LADRC (no TDC)", plain.column("t"), plain.column("f_psi"), colour::kGreen, 1, 1.8));
  c.series.push_back(reference("true f, LADRC (no TDC)", t, eso.f_seen(plain), colour::kBlack));
  c.series.push_back(line("ESO estimate z3, LADRC + TDC", tdc.column("t"), tdc.column("f_psi"), colour::kBlue, 1, 1.2));
  c.series.push_back(reference("true f, LADRC + TDC", t, eso.f_seen(tdc), colour::kGrey));
  return {a, b, c};
}

std::string back_within(const RecoveryFigure& r) { return r.recovered ? cell(r.time, 3) : std::string("never"); }

std::string text(const Measured& m, const YawObserver& eso, const FlightBook& book, const ReportInputs& in) {
  const double onset = experiment_spec(kExperiment).onset;
  std::vector<std::vector<std::string>> rows;
  for (Variant v : kVariants) {
    const RecoveryFigure& r = m.recovery[v];
    rows.push_back(
        {variant_label(v), cell(m.band[v], 3), cell(r.peak, 3), cell(r.peak_time - onset, 3), back_within(r)});
  }
  std::ostringstream md;
  md << "`paper_disturbance.json`. The disturbance is W3 = 3 rad/s² on the yaw acceleration over [8, 8.5] s; 5 % "
        "noise (sigma 0.025 rad) on the measured yaw only. **Band**: the largest yaw error over [5, 8) s, before the "
        "disturbance (noise alone), at least 0.01 rad (2 % of the step); **recovery**: from the onset until the error "
        "stays within the band to the end. **True total disturbance** (panel c): in the yaw ESO's model "
        "ψ'' = f + b0·u, f_true(k) = (dψ(k+1) - dψ(k))/Ts - b0·u(k), from the true yaw rate of the trace (the exact "
        "mean acceleration over the period, whatever causes it: W3, coupling, rotor clamping, the b0 mismatch) and "
        "the command u = Uc4 the loop issued; b0 = "
     << cell(eso.b0, 4) << " (the gains under test; the nominal 1/Jz is "
     << cell(1.0 / book.get({kExperiment, kLadrcTdc}).plant.inertia_z, 4)
     << "). Raw f_true is dominated by (1/Jz - b0)·u with a noisy u, far faster than any observer can follow; "
        "an observer with all poles at w0 = "
     << cell(eso.w0, 4)
     << " rad/s reports at best f_true filtered by "
        "w0³/(s + w0)³ (the ESO's transfer from f to z3), delayed one period (z3(k) has seen the period ending at "
        "k). Panel (c) draws that, as the dashed \"true f\". With the TDC on, the processor cancels most of W3 "
        "before the ESO sees it, so its f is smaller.\n\n";
  md << markdown_table({"controller", "band [rad]", "peak error after onset [rad]", "peak at [s after onset]",
                        "back within band [s after onset]"},
                       rows);
  md << "\nESO vs true f (as seen through the observer's poles) over [7.5, 10) s: RMS difference "
     << cell(m.eso_rms[kLadrc], 3) << " rad/s² (LADRC), " << cell(m.eso_rms[kLadrcTdc], 3)
     << " rad/s² (LADRC + TDC), against a 3 rad/s² pulse: what "
        "remains is the 5 % yaw measurement noise passed through the observer.\n\n";
  md << commands_block(book, kExperiment, in.gains_argument);
  return md.str();
}

std::vector<ClaimRow> claims(const Measured& m) {
  const ExperimentSpec& e = experiment_spec(kExperiment);
  const Thresholds& th = kThresholds;
  const PerVariant<RecoveryFigure>& rec = m.recovery;
  auto recovery_text = [&](Variant v) { return rec[v].recovered ? cell(rec[v].time, 3) + " s" : std::string("never"); };
  std::vector<ClaimRow> rows;

  rows.push_back(with_ours(
      {.figure = "Fig. 9",
       .claim = "after the disturbance the yaw returns to a stable state within 2 s",
       .paper = "≤ 2 s",
       .verdict = rec[kLadrcTdc].recovered ? at_most(rec[kLadrcTdc].time, th.recovery_bound, th.recovery_slack)
                                           : Verdict::kNotReproduced,
       .rule = "reproduced if back within the pre-disturbance noise band ≤ " + cell(th.recovery_bound) +
               " s after the onset; partly if ≤ " + cell(th.recovery_bound + th.recovery_slack) + " s",
       .note = "Band " + cell(m.band[kLadrcTdc], 3) +
               " rad. The paper's disturbance size and its 'stable' criterion are not given; "
               "ours is 3 rad/s² for 0.5 s and the noise band."},
      recovery_text));

  rows.push_back(with_ours(
      {.figure = "Fig. 9",
       .claim = "the yaw error stays below 0.07 rad under the disturbance",
       .paper = "< 0.07 rad",
       .verdict = at_most(rec[kLadrcTdc].peak, th.peak_bound, th.peak_slack),
       .rule = "reproduced if the peak |ψ_ref - ψ| from the onset on is ≤ " + cell(th.peak_bound) +
               " rad; partly if ≤ " + cell(th.peak_bound + th.peak_slack),
       .note = "The peak scales with the disturbance, whose size the paper does not give: with ours "
               "(3 rad/s², 0.5 s) the bound is a statement about our scenario, not a reproduction of theirs."},
      [&](Variant v) { return cell(rec[v].peak, 3) + " rad"; }));

  const bool lower = rec[kLadrcTdc].peak < rec[kPid].peak;
  const bool sooner = rec[kLadrcTdc].recovered && (!rec[kPid].recovered || rec[kLadrcTdc].time <= rec[kPid].time);
  rows.push_back(with_ours(
      {.figure = "Fig. 9",
       .claim = "LADRC rejects the disturbance better than PID",
       .paper = "curves only",
       .verdict = both_or_one(lower, sooner),
       .rule = "reproduced if LADRC + TDC has the smaller peak error and recovers no later than PID",
       .note = "Our PID is hand-picked, not tuned: any LADRC-vs-PID comparison favours the tuned controller."},
      [&](Variant v) { return "peak " + cell(rec[v].peak, 3) + " rad, back in " + recovery_text(v); }));

  rows.push_back(
      {.figure = "Fig. 9(c)",
       .claim = "the LESO estimates the total disturbance",
       .paper = "curve only",
       .ladrc_tdc = "RMS(z3 - f_true) " + cell(m.eso_rms[kLadrcTdc], 3) +
                    " rad/s² (against raw f_true: " + cell(m.eso_raw_rms[kLadrcTdc], 3) + ")",
       .ladrc =
           "RMS(z3 - f_true) " + cell(m.eso_rms[kLadrc], 3) + " rad/s² (raw: " + cell(m.eso_raw_rms[kLadrc], 3) + ")",
       .pid = "no observer",
       .verdict = at_most(m.eso_rms[kLadrc], th.eso_fraction * e.disturbance, th.eso_slack_fraction * e.disturbance),
       .rule = "reproduced if the RMS of z3 - f_true (filtered by w0³/(s + w0)³) over [7.5, 10) s is ≤ " +
               cell(100 * th.eso_fraction) + " % of the " + cell(e.disturbance) +
               " rad/s² pulse (plain LADRC, whose ESO carries the whole disturbance); partly if ≤ " +
               cell(100 * (th.eso_fraction + th.eso_slack_fraction)) + " %",
       .note = "Compared with the true f filtered by the observer's own poles (an exact observer's view), so the "
               "residual is the yaw measurement noise passed through the observer, not its lag. Against the raw, "
               "unfiltered f_true (in brackets) the error is as large as the pulse: the raw f is dominated by "
               "(1/Jz - b0)·u with a noisy command u, which no observer of this bandwidth can follow (and the figure "
               "shows)."});
  return rows;
}

}  // namespace

FigureContent figure09_disturbance(const FlightBook& book, const ReportInputs& in) {
  const YawObserver eso = yaw_observer(book.get({kExperiment, kLadrcTdc}), in);
  const Measured m = measure(book, eso);
  return {panels(book, eso), text(m, eso, book, in), claims(m)};
}

}  // namespace ladrc::report

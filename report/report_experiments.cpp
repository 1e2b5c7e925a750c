#include "report/report_experiments.hpp"

#include <sstream>
#include <stdexcept>

#include "config/plant_keys.hpp"
#include "report/report_figure_kit.hpp"
#include "report/report_flight_book.hpp"

namespace ladrc::report {
namespace {

using enum Variant;

// The report's figures in order: the file that draws each from the flights, and its frame.
struct FigureEntry {
  FigureContent (*draw)(const FlightBook&, const ReportInputs&);
  const char* stem;     // data/<stem>.dat, plots/<stem>.gp, <stem>.png
  const char* heading;  // the report's section
  const char* title;    // above the panels
  int rows, columns;    // the grid of panels
  int width, height;    // [px]
};
constexpr FigureEntry kFigures[] = {
    {figure06_yaw_optimisation, "fig06_yaw_optimisation", "Figure 6: yaw before and after optimisation",
     "Fig. 6 - yaw step of 0.5 rad at 1 s, LADRC gains before and after tuning", 1, 2, 1200, 480},
    {figure07_attitude_steps, "fig07_attitude_steps", "Figure 7: attitude rectangular-wave steps",
     "Fig. 7 - 0.2 rad rectangular pulses on yaw (3 s), roll (6 s), pitch (9 s), altitude held at 1 m", 1, 2, 1300,
     500},
    {figure08_hover_noise, "fig08_hover_noise", "Figure 8: hover at (2, -2, 1) with 5 % noise",
     "Fig. 8 - from rest at the origin to hover at (2, -2, 1) m, 5 % measurement noise (true positions drawn)", 1, 2,
     1300, 500},
    {figure09_disturbance, "fig09_disturbance",
     "Figure 9: yaw disturbance rejection and the ESO's total-disturbance estimate",
     "Fig. 9 - yaw step to 0.5 rad at 1 s, 3 rad/s² yaw disturbance pulse over [8, 8.5] s, 5 % noise on measured yaw",
     2, 2, 1300, 900},
    {figure10_parameter_robustness, "fig10_parameter_robustness",
     "Figure 10: yaw with mass +30 % and inertia -30 %, gains unchanged",
     "Fig. 10 - yaw step of 0.5 rad at 1 s on the nominal plant, mass +30 % and inertia -30 % (controllers keep the "
     "nominal model)",
     2, 2, 1300, 900},
    {figure11_rotor_fault, "fig11_rotor_fault", "Figure 11: 20 % loss of rotor 1 at 20 s in hover, 5 % noise",
     "Fig. 11 - hover at (2, -2, 1) m, rotor 1 at 80 % from 20 s (dashed grey line), 5 % noise", 3, 2, 1300, 1150},
    {figure12_ellipse_fault, "fig12_ellipse_fault", "Figure 12: the ellipse (4.1) with and without fault tolerance",
     "Fig. 12 - ellipse x = 12 sin 0.5t, y = 6 cos 0.5t, z = 10 m; rotor 1 at 80 % from 20 s; 5 % noise", 2, 2, 1300,
     950},
    {figure13_control_inputs, "fig13_control_inputs", "Figure 13: the control inputs on the faulty ellipse",
     "Fig. 13 - commands sent to the mixer U1..U4 on the faulty ellipse (rotor 1 at 80 % from 20 s, dashed line)", 4, 2,
     1300, 1150},
};

}  // namespace

std::vector<std::string> figure_stems() {
  std::vector<std::string> stems;
  for (const FigureEntry& e : kFigures) stems.push_back(e.stem);
  return stems;
}

namespace {

FigureSection figure_section(const FigureEntry& entry, FigureContent&& content) {
  FigureSection s;
  s.heading = entry.heading;
  s.figure.stem = entry.stem;
  s.figure.title = entry.title;
  s.figure.rows = entry.rows;
  s.figure.columns = entry.columns;
  s.figure.width = entry.width;
  s.figure.height = entry.height;
  s.figure.panels = std::move(content.panels);
  s.markdown = std::move(content.markdown);
  return s;
}

// The paper's section-4 experiments the overall claim counts: every experiment but
// yaw_nominal, which is mass_plus30's nominal twin rather than an experiment of the paper.
constexpr Experiment kPaperExperiments[] = {
    Experiment::kAttitudeSteps,  Experiment::kHoverNoise, Experiment::kDisturbance, Experiment::kMassPlus30,
    Experiment::kInertiaMinus30, Experiment::kRotorFault, Experiment::kEllipseFault};

ClaimRow overall_claim(const FlightBook& book) {
  int wins = 0, total = 0;
  std::string losses;
  for (Experiment e : kPaperExperiments) {
    ++total;
    const double tdc = total_iae(book.get({e, kLadrcTdc}));
    const double pid = total_iae(book.get({e, kPid}));
    if (tdc < pid)
      ++wins;
    else
      losses += (losses.empty() ? "" : ", ") + std::string(experiment_spec(e).key) + " (" + cell(tdc, 3) + " vs " +
                cell(pid, 3) + ")";
  }
  int plain_wins = 0;
  for (Experiment e : kPaperExperiments)
    plain_wins += total_iae(book.get({e, kLadrc})) < total_iae(book.get({e, kPid}));
  return {
      .figure = "Sec. 4, 5",
      .claim = "LADRC (with TDC) performs better than PID, with or without faults",
      .paper = "qualitative",
      .ladrc_tdc = "lower IAE than PID in " + std::to_string(wins) + " of " + std::to_string(total) + " experiments",
      .ladrc = "lower IAE than PID in " + std::to_string(plain_wins) + " of " + std::to_string(total),
      .pid = "baseline",
      .verdict = wins == total ? Verdict::kReproduced : (2 * wins > total ? Verdict::kPartly : Verdict::kNotReproduced),
      .rule =
          "reproduced if LADRC + TDC has the lower total IAE of the tracked channels in every experiment; "
          "partly in a majority",
      .note = (losses.empty() ? std::string("No exception. ") : "PID is better in: " + losses + ". ") +
              "Our PID baseline is hand-picked, not tuned, so this compares a tuned controller with an untuned "
              "one."};
}

// `sample_time`: the airframe's the flights flew (the gains' airframe, Table 1 without one).
std::string definitions(double sample_time) {
  const Thresholds& th = kThresholds;
  std::ostringstream md;
  md << "- **LADRC + TDC** is the paper's \"LADRC fault tolerant controller\": the tuned LADRC cascade with the "
        "time-delay-control fault processor between it and the mixer (default filter_tau 0.1 s, "
        "docs/fault_tolerance.md). **LADRC** is the same cascade without the processor (the gains were tuned that "
        "way: the paper job leaves the processor off). **PID** is the paper's baseline, the hand-picked PID set of "
        "`configs/gains/hand_picked.json` (the gains file's `pid` section when it has one), without the processor, as "
        "in the paper's Fig. 13(b).\n"
     << "- Every number is computed from the true states of the flights, one sample per control period (Ts = "
     << config::shortest(sample_time)
     << " s), the same numbers `ladrc-tune simulate --trace` writes; overshoot, rise and settling are the rollout "
        "metrics "
        "(docs/model.md), i.e. what `simulate` prints.\n"
     << "- **Verdicts**: *reproduced* when our number meets the rule in the row; *partly* when the qualitative claim "
        "holds but the number misses, or one of two conditions holds; *not reproduced* otherwise. The thresholds: "
        "overshoot within ±"
     << th.overshoot_tolerance_pp << " pp; coupling below " << 100 * th.coupling_fraction
     << " % of the pulse; curves coincide when max |Δψ| ≤ " << 100 * th.coincide_fraction
     << " % of the step; fault recovery when the fault-induced deviation is below " << 1000 * th.fault_threshold
     << " mm for good.\n";
  return md.str();
}

// One row per flight: whether it diverged, the IAE of each tracked channel, effort, saturation.
std::string flights_table(const std::vector<Flight>& flights) {
  std::vector<std::vector<std::string>> rows;
  for (const Flight& f : flights) {
    std::string channels;
    for (int c = 0; c < simulation::kChannelCount; ++c) {
      const simulation::ChannelMetrics& m = f.metrics.channels[c];
      if (!m.tracked) continue;
      channels += (channels.empty() ? "" : ", ") + std::string(simulation::kChannelNames[c]) + " " + cell(m.iae, 3);
    }
    rows.push_back({"`" + f.spec.id + "`",
                    f.metrics.diverged ? "**diverged** at " + cell(f.metrics.divergence_time, 4) + " s" : "no",
                    channels, cell(f.metrics.effort, 3), pct(100 * f.metrics.saturation_fraction)});
  }
  return markdown_table({"flight", "diverged", "IAE per tracked channel", "effort [s]", "saturated periods"}, rows);
}

// The flights whose rotors sat at a limit too often for the linear analysis to describe them.
std::string saturation_warning(const std::vector<Flight>& flights) {
  std::string saturated;
  int saturated_count = 0;
  for (const Flight& f : flights) {
    if (f.metrics.saturation_fraction > kThresholds.saturation_warning) {
      ++saturated_count;
      saturated += (saturated.empty() ? "" : ", ") + std::string("`") + f.spec.id + "` " +
                   pct(100 * f.metrics.saturation_fraction);
    }
  }
  if (saturated_count == 0) return "";
  return "- **Rotors saturated in more than " + pct(100 * kThresholds.saturation_warning) +
         " of the control periods in " + std::to_string(saturated_count) + " of " + std::to_string(flights.size()) +
         " flights** (" + saturated +
         "). Where this happens the controller chatters between the rotor limits on measurement noise (Fig. 13 "
         "shows U1 and U3); a cost of the tracking error alone (the paper's ITAE) neither sees nor penalises it; the "
         "shipped job's saturation, smoothness and tilt terms do (docs/jobs.md). Numbers "
         "from those flights describe a bang-bang controller, not the linear LADRC of the paper.\n";
}

}  // namespace

ReportContent build_report(const ReportInputs& in) {
  if (in.tuned == nullptr || in.initial == nullptr) throw std::logic_error("build_report: gains missing");
  FlightBook book = FlightBook::fly(*in.tuned, *in.initial, in.scenarios);
  ReportContent out;
  for (const FigureEntry& entry : kFigures) {
    FigureContent content = entry.draw(book, in);
    out.claims.insert(out.claims.end(), content.claims.begin(), content.claims.end());
    out.figures.push_back(figure_section(entry, std::move(content)));
  }
  out.claims.push_back(overall_claim(book));
  out.definitions_markdown = definitions(in.scenarios.airframe().sample_time);
  out.warnings_markdown = saturation_warning(book.all());
  out.flights_markdown = flights_table(book.all());
  out.flights = std::move(book).release();
  return out;
}

}  // namespace ladrc::report

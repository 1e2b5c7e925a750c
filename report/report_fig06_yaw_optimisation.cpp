// Figure 6: the nominal yaw step flown with the initial (hand-picked) gains and with the
// gains under test, beside the tuning history; the claim "after optimisation the yaw
// converges faster and fluctuates less".

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/report_figure_kit.hpp"

namespace ladrc::report {
namespace {

using enum Variant;
using simulation::Channel;

constexpr FlightKey kBefore{Experiment::kYawNominal, kLadrc, Twin::kInitialGains};
constexpr FlightKey kAfter{Experiment::kYawNominal, kLadrc};

Panel yaw_panel(const Flight& before, const Flight& after) {
  Panel a{.title = "(a) yaw response, nominal plant, no noise",
          .xlabel = "t [s]",
          .ylabel = "yaw ψ [rad]",
          .key = "bottom right"};
  a.series.push_back(reference("reference ψ_ref", after.column("t"), after.column("psi_ref")));
  a.series.push_back(
      line("before: initial (hand-picked) gains", before.column("t"), before.column("psi"), colour::kOrange));
  a.series.push_back(line("after: tuned gains", after.column("t"), after.column("psi"), colour::kBlue));
  return a;
}

// The best cost of each stage per optimiser iteration; the yaw stage (this figure's loop) thicker.
Panel history_panel(const std::vector<HistoryRow>& history) {
  Panel b{.title = history.empty() ? "(b) cost vs iteration: no tuning history given"
                                   : "(b) best cost per stage vs iteration",
          .xlabel = "optimiser iteration",
          .ylabel = "best stage cost (the job's cost)",
          .column = 1,
          .log_y = true};
  std::vector<std::string> stages;
  for (const HistoryRow& r : history) {
    if (std::find(stages.begin(), stages.end(), r.stage) == stages.end()) stages.push_back(r.stage);
  }
  const char* stage_colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
  for (std::size_t k = 0; k < stages.size(); ++k) {
    std::vector<double> x, y;
    for (const HistoryRow& r : history) {
      if (r.stage == stages[k] && r.best > 0.0) {
        x.push_back(static_cast<double>(r.iteration));
        y.push_back(r.best);
      }
    }
    b.series.push_back(line("stage " + stages[k], x, y, stage_colours[k % 6], 1, stages[k] == "yaw" ? 2.4 : 1.4));
  }
  return b;
}

std::string settling(const simulation::ChannelMetrics& m) { return seconds(m.settled ? m.settling_time : NAN); }

std::string text(const simulation::ChannelMetrics& cb, const simulation::ChannelMetrics& ca, const FlightBook& book,
                 const ReportInputs& in) {
  std::ostringstream md;
  md << "The nominal yaw step (`paper_mass_plus30.json` with its `plant_variation` removed: 0.5 rad at 1 s, "
        "hovering at 1 m, no noise) flown by LADRC with the job's initial gains (the hand-picked set, "
        "`configs/gains/hand_picked.json`) and with the gains under test. Panel (b) is the tuning history";
  md << (in.history.empty() ? " (none given: pass `--history history.csv`)" : " from `" + in.history_source + "`")
     << ": the best cost of each stage after every optimiser iteration (each stage has its own cost, so compare "
        "shapes, not levels).\n\n";
  md << markdown_table(
      {"gains", "overshoot", "rise 10-90 %", "settling (2 %)", "ITAE [rad s²]"},
      {{"before (hand-picked)", pct(cb.overshoot_percent), seconds(cb.rise_time), settling(cb), cell(cb.itae, 4)},
       {"after (tuned)", pct(ca.overshoot_percent), seconds(ca.rise_time), settling(ca), cell(ca.itae, 4)}});
  md << "\n" << commands_block(book, {kBefore, kAfter}, in.gains_argument);
  return md.str();
}

ClaimRow claim(const simulation::ChannelMetrics& cb, const simulation::ChannelMetrics& ca) {
  const bool faster = (ca.settled ? ca.settling_time : INFINITY) < (cb.settled ? cb.settling_time : INFINITY);
  const bool calmer = ca.overshoot_percent <= cb.overshoot_percent + 1e-9;
  ClaimRow c{.figure = "Fig. 6",
             .claim = "after optimisation the yaw converges faster and fluctuates less",
             .paper = "curves only",
             .ladrc_tdc = "-",
             .ladrc = "settling " + seconds(cb.settling_time) + " → " + seconds(ca.settling_time) + ", overshoot " +
                      pct(cb.overshoot_percent) + " → " + pct(ca.overshoot_percent),
             .pid = "-",
             .verdict = both_or_one(faster, calmer),
             .rule = "reproduced if the tuned settling time is shorter and its overshoot no larger",
             .note =
                 "Our 'before' is our hand-picked set, not the paper's (unstated) initial gains; the shape of the "
                 "comparison, not its numbers, is what can be compared."};
  if (!faster) c.note += " The tuned gains do not settle faster on this step.";
  if (!calmer) c.note += " The tuned gains overshoot more: the paper job's cost has no overshoot term.";
  return c;
}

}  // namespace

FigureContent figure06_yaw_optimisation(const FlightBook& book, const ReportInputs& in) {
  const Flight& before = book.get(kBefore);
  const Flight& after = book.get(kAfter);
  const simulation::ChannelMetrics& cb = channel(before, Channel::kPsi);
  const simulation::ChannelMetrics& ca = channel(after, Channel::kPsi);
  return {{yaw_panel(before, after), history_panel(in.history)}, text(cb, ca, book, in), {claim(cb, ca)}};
}

}  // namespace ladrc::report

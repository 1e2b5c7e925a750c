#include "report/report_experiments.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "simulation/scenario.hpp"

namespace ladrc::report {
namespace {

using simulation::Channel;

// Colours: one per controller (LADRC + TDC blue as the paper's Fig. 12, without TDC green,
// PID red), one per axis in multi-axis panels; references in the axis colour, dashed.
constexpr const char* kBlue = "#1f4e9c";
constexpr const char* kGreen = "#2e8b57";
constexpr const char* kRed = "#c0392b";
constexpr const char* kOrange = "#e08a00";
constexpr const char* kBlack = "#000000";
constexpr const char* kGrey = "#707070";
constexpr const char* kAxisColour[3] = {"#1f77b4", "#d62728", "#2ca02c"};

// Thresholds of the verdicts, stated once so the report can print them.
constexpr double kOvershootTolerancePp = 2.0;  // |ours - paper| in percentage points
constexpr double kCoincideFraction = 0.02;     // "curves coincide": max |dpsi| <= 2 % of the step
constexpr double kCoincidePartlyFraction = 0.05;
constexpr double kCouplingFraction = 0.05;  // "almost no effect": off-axis error <= 5 % of the pulse
constexpr double kFaultThreshold = 0.005;   // fault-induced deviation back below 5 mm
constexpr double kQuietTime = 2.0;          // s a reference must hold before its error counts as coupling

struct Variant {
  const char* key;
  const char* label;
  ReportController controller;
  bool processor;
  const char* colour;
};
constexpr Variant kVariants[3] = {{"ladrc_tdc", "LADRC + TDC", ReportController::kLadrc, true, kBlue},
                                  {"ladrc", "LADRC (no TDC)", ReportController::kLadrc, false, kGreen},
                                  {"pid", "PID", ReportController::kPid, false, kRed}};
constexpr int kTdc = 0, kLadrc = 1, kPid = 2;

class FlightBook {
 public:
  void add(Flight f) { flights_.push_back(std::move(f)); }
  const Flight& get(const std::string& id) const {
    for (const Flight& f : flights_) {
      if (f.spec.id == id) return f;
    }
    throw std::logic_error("report: no flight " + id);
  }
  std::vector<Flight>& all() { return flights_; }

 private:
  std::vector<Flight> flights_;
};

std::string id(const std::string& experiment, int variant, const std::string& twin = "") {
  return experiment + "/" + kVariants[variant].key + (twin.empty() ? "" : "/" + twin);
}

Series line(const std::string& title, std::vector<double> x, std::vector<double> y, const std::string& colour,
            int dash = 1, double width = 1.6) {
  Series s;
  s.title = title;
  s.x = std::move(x);
  s.y = std::move(y);
  s.style.colour = colour;
  s.style.dash = dash;
  s.style.width = width;
  return s;
}

Series reference(const std::string& title, std::vector<double> x, std::vector<double> y,
                 const std::string& colour = kBlack) {
  return line(title, std::move(x), std::move(y), colour, 2, 1.3);
}

Series hline(const std::string& title, double x0, double x1, double y, const std::string& colour = kGrey) {
  return line(title, {x0, x1}, {y, y}, colour, 3, 1.2);
}

std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(std::min(a.size(), b.size()));
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

const simulation::ChannelMetrics& channel(const Flight& f, simulation::Channel c) {
  return f.metrics.channels[static_cast<int>(c)];
}

std::string pct(double v) { return cell(v, 3) + " %"; }
std::string mm(double metres) { return cell(1000.0 * metres, 3) + " mm"; }
std::string seconds(double v) { return std::isfinite(v) ? cell(v, 3) + " s" : std::string("never"); }

double total_iae(const Flight& f) {
  double sum = 0.0;
  for (const simulation::ChannelMetrics& c : f.metrics.channels) {
    if (c.tracked) sum += c.iae;
  }
  return sum;
}

// |r - p| of the true position, x, y, z.
std::vector<double> position_error(const Flight& f) {
  return distance_series(f.column("x_ref"), f.column("y_ref"), f.column("z_ref"), f.column("x"), f.column("y"),
                         f.column("z"));
}

std::vector<double> fault_deviation(const Flight& faulty, const Flight& healthy) {
  return distance_series(faulty.column("x"), faulty.column("y"), faulty.column("z"), healthy.column("x"),
                         healthy.column("y"), healthy.column("z"));
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream out;
  out << "|";
  for (const std::string& h : header) out << " " << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << "\n";
  for (const auto& r : rows) {
    out << "|";
    for (const std::string& c : r) out << " " << c << " |";
    out << "\n";
  }
  return out.str();
}

std::string commands_block(const FlightBook& book, const std::vector<std::string>& ids, const std::string& gains) {
  std::string out = "Reproduce any curve with `simulate --trace` (same numbers):\n\n";
  for (const std::string& i : ids) out += "    " + simulate_command_for(book.get(i).spec, gains) + "\n";
  return out + "\n";
}

// ---- Figure 6: yaw before and after optimisation -------------------------------------

FigureSection figure6(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  const Flight& before = book.get("yaw_nominal/hand_picked");
  const Flight& after = book.get(id("yaw_nominal", kLadrc));
  FigureSection s;
  s.heading = "Figure 6: yaw before and after optimisation";
  Figure& f = s.figure;
  f.stem = "fig06_yaw_optimisation";
  f.title = "Fig. 6 - yaw step of 0.5 rad at 1 s, LADRC gains before and after tuning";
  f.columns = 2;
  f.width = 1200;
  f.height = 480;
  Panel a;
  a.title = "(a) yaw response, nominal plant, no noise";
  a.xlabel = "t [s]";
  a.ylabel = "yaw ψ [rad]";
  a.key = "bottom right";
  a.series.push_back(reference("reference ψ_ref", after.column("t"), after.column("psi_ref")));
  a.series.push_back(line("before: initial (hand-picked) gains", before.column("t"), before.column("psi"), kOrange));
  a.series.push_back(line("after: tuned gains", after.column("t"), after.column("psi"), kBlue));
  f.panels.push_back(a);
  Panel b;
  b.column = 1;
  b.title =
      in.history.empty() ? "(b) cost vs iteration: no tuning history given" : "(b) best cost per stage vs iteration";
  b.xlabel = "optimiser iteration";
  b.ylabel = "best stage cost (mean ITAE) [s²·unit]";
  b.log_y = true;
  std::vector<std::string> stages;
  for (const HistoryRow& r : in.history) {
    if (std::find(stages.begin(), stages.end(), r.stage) == stages.end()) stages.push_back(r.stage);
  }
  const char* stage_colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
  for (std::size_t k = 0; k < stages.size(); ++k) {
    std::vector<double> x, y;
    for (const HistoryRow& r : in.history) {
      if (r.stage == stages[k] && r.best > 0.0) {
        x.push_back(static_cast<double>(r.iteration));
        y.push_back(r.best);
      }
    }
    b.series.push_back(line("stage " + stages[k], x, y, stage_colours[k % 6], 1, stages[k] == "yaw" ? 2.4 : 1.4));
  }
  f.panels.push_back(b);

  const auto& cb = channel(before, simulation::Channel::kPsi);
  const auto& ca = channel(after, simulation::Channel::kPsi);
  std::ostringstream md;
  md << "The nominal yaw step (`paper_mass_plus30.json` with its `plant_variation` removed: 0.5 rad at 1 s, "
        "hovering at 1 m, no noise) flown by LADRC with the job's initial gains (the hand-picked set, "
        "`configs/gains/hand_picked.json`) and with the gains under test. Panel (b) is the tuning history";
  md << (in.history.empty() ? " (none given: pass `--history history.csv`)" : " from `" + in.history_source + "`")
     << ": the best cost of each stage after every optimiser iteration (each stage has its own cost, so compare "
        "shapes, not levels).\n\n";
  md << markdown_table({"gains", "overshoot", "rise 10-90 %", "settling (2 %)", "ITAE [rad s²]"},
                       {{"before (hand-picked)", pct(cb.overshoot_percent), seconds(cb.rise_time),
                         seconds(cb.settled ? cb.settling_time : NAN), cell(cb.itae, 4)},
                        {"after (tuned)", pct(ca.overshoot_percent), seconds(ca.rise_time),
                         seconds(ca.settled ? ca.settling_time : NAN), cell(ca.itae, 4)}});
  md << "\n" << commands_block(book, {"yaw_nominal/hand_picked", id("yaw_nominal", kLadrc)}, in.gains_argument);
  s.markdown = md.str();

  ClaimRow c;
  c.figure = "Fig. 6";
  c.claim = "after optimisation the yaw converges faster and fluctuates less";
  c.paper = "curves only";
  const double ts_before = cb.settled ? cb.settling_time : INFINITY;
  const double ts_after = ca.settled ? ca.settling_time : INFINITY;
  c.ladrc = "settling " + seconds(cb.settling_time) + " → " + seconds(ca.settling_time) + ", overshoot " +
            pct(cb.overshoot_percent) + " → " + pct(ca.overshoot_percent);
  c.ladrc_tdc = "-";
  c.pid = "-";
  const bool faster = ts_after < ts_before;
  const bool calmer = ca.overshoot_percent <= cb.overshoot_percent + 1e-9;
  c.verdict = faster && calmer ? Verdict::kReproduced : (faster || calmer ? Verdict::kPartly : Verdict::kNotReproduced);
  c.rule = "reproduced if the tuned settling time is shorter and its overshoot no larger";
  c.note =
      "Our 'before' is our hand-picked set, not the paper's (unstated) initial gains; the shape of the comparison, "
      "not its numbers, is what can be compared.";
  if (!faster) c.note += " The tuned gains do not settle faster on this step.";
  if (!calmer) c.note += " The tuned gains overshoot more: the job's ITAE cost has no overshoot term.";
  claims.push_back(c);
  return s;
}

// ---- Figure 7: attitude rectangular-wave steps ---------------------------------------

Panel attitude_panel(const Flight& f, const std::string& title, bool legend_refs, bool with_setpoints = true) {
  Panel p;
  p.title = title;
  p.xlabel = "t [s]";
  p.ylabel = "attitude [rad]";
  p.key = "top left";
  const char* names[3] = {"phi", "theta", "psi"};
  const char* labels[3] = {"roll φ", "pitch θ", "yaw ψ"};
  const std::vector<double> t = f.column("t");
  for (int k = 0; k < 3; ++k) {
    if (with_setpoints) {
      p.series.push_back(reference(legend_refs ? std::string(labels[k]) + " reference" : "", t,
                                   f.column(std::string(names[k]) + "_ref"), kAxisColour[k]));
    }
    p.series.push_back(line(labels[k], t, f.column(names[k]), kAxisColour[k]));
  }
  return p;
}

FigureSection figure7(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 7: attitude rectangular-wave steps";
  Figure& f = s.figure;
  f.stem = "fig07_attitude_steps";
  f.title = "Fig. 7 - 0.2 rad rectangular pulses on yaw (3 s), roll (6 s), pitch (9 s), altitude held at 1 m";
  f.columns = 2;
  f.width = 1300;
  f.height = 500;
  const Flight& tdc = book.get(id("attitude_steps", kTdc));
  const Flight& pid = book.get(id("attitude_steps", kPid));
  const Flight& plain = book.get(id("attitude_steps", kLadrc));
  Panel a = attitude_panel(tdc, "(a) LADRC + TDC (dashed: references)", false);
  a.ymin = -0.08;
  a.ymax = 0.3;
  Panel b = attitude_panel(pid, "(b) PID (dashed: references)", false);
  b.column = 1;
  b.ymin = a.ymin;
  b.ymax = a.ymax;
  f.panels = {a, b};

  // Overshoot per axis from the rollout metrics (worst of the pulse's two edges), and the
  // coupling: error of an axis while its own reference has been still for kQuietTime.
  const simulation::Channel axes[3] = {simulation::Channel::kPsi, simulation::Channel::kPhi,
                                       simulation::Channel::kTheta};
  const char* axis_names[3] = {"yaw ψ", "roll φ", "pitch θ"};
  const char* columns[3] = {"psi", "phi", "theta"};
  const double paper[3] = {10.02, 7.56, 7.48};
  const Flight* flights[3] = {&tdc, &plain, &pid};
  double coupling[3][3];  // [variant][axis]
  for (int v = 0; v < 3; ++v) {
    const std::vector<double> t = flights[v]->column("t");
    for (int k = 0; k < 3; ++k) {
      coupling[v][k] = quiet_error(t, flights[v]->column(std::string(columns[k]) + "_ref"),
                                   flights[v]->column(columns[k]), kQuietTime);
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (int k = 0; k < 3; ++k) {
    rows.push_back({axis_names[k], pct(paper[k]), pct(channel(tdc, axes[k]).overshoot_percent),
                    pct(channel(plain, axes[k]).overshoot_percent), pct(channel(pid, axes[k]).overshoot_percent),
                    cell(1000 * coupling[kTdc][k], 3), cell(1000 * coupling[kLadrc][k], 3),
                    cell(1000 * coupling[kPid][k], 3)});
  }
  std::ostringstream md;
  md << "Attitude mode (`paper_attitude_steps.json`): the angle loops follow the references directly, x and y are "
        "not controlled. Overshoot is the worst of each pulse's two edges (rollout metrics, `simulate` prints the "
        "same); coupling is the largest error of an axis while its own reference has been still for at least "
     << kQuietTime << " s, i.e. what the other axes' pulses push into it (plus noise: none here).\n\n";
  md << markdown_table({"axis", "paper overshoot", "LADRC + TDC", "LADRC", "PID", "coupling LADRC+TDC [mrad]",
                        "coupling LADRC [mrad]", "coupling PID [mrad]"},
                       rows);
  md << "\n"
     << commands_block(book, {id("attitude_steps", kTdc), id("attitude_steps", kLadrc), id("attitude_steps", kPid)},
                       in.gains_argument);
  s.markdown = md.str();

  for (int k = 0; k < 3; ++k) {
    ClaimRow c;
    c.figure = "Fig. 7";
    c.claim = std::string(axis_names[k]) +
              " overshoot on the rectangular wave (the paper lists 10.02, 7.56, 7.48 % "
              "'respectively'; we read yaw, roll, pitch, the order of the steps)";
    c.paper = cell(paper[k], 4) + " %";
    const double ours = channel(tdc, axes[k]).overshoot_percent;
    c.ladrc_tdc = pct(ours);
    c.ladrc = pct(channel(plain, axes[k]).overshoot_percent);
    c.pid = pct(channel(pid, axes[k]).overshoot_percent);
    c.verdict = matches_or_below(ours, paper[k], kOvershootTolerancePp);
    c.rule = "reproduced if within ±" + cell(kOvershootTolerancePp) +
             " pp of the paper; partly if lower (the 'small "
             "overshoot' holds, the number does not)";
    const double diff = ours - paper[k];
    c.note =
        "ours " + cell(std::fabs(diff), 3) + " pp " + (diff < 0 ? "below" : "above") +
        " the paper. The paper gives neither its pulse amplitude nor usable gains (Table 3 lost rows); our gains "
        "minimise ITAE on our 0.2 rad pulses with no overshoot term, so the overshoot is whatever that optimum has.";
    claims.push_back(c);
  }
  ClaimRow c;
  c.figure = "Fig. 7";
  c.claim = "when one angle changes there is almost no effect on the others, unlike PID";
  c.paper = "curves only";
  auto worst = [&](int v) { return std::max({coupling[v][0], coupling[v][1], coupling[v][2]}); };
  c.ladrc_tdc = "max " + cell(1000 * worst(kTdc), 3) + " mrad (" + pct(100 * worst(kTdc) / 0.2) + " of the pulse)";
  c.ladrc = "max " + cell(1000 * worst(kLadrc), 3) + " mrad";
  c.pid = "max " + cell(1000 * worst(kPid), 3) + " mrad (" + pct(100 * worst(kPid) / 0.2) + ")";
  const bool small = worst(kTdc) <= kCouplingFraction * 0.2;
  const bool better = worst(kTdc) < worst(kPid);
  c.verdict = small && better ? Verdict::kReproduced : (small || better ? Verdict::kPartly : Verdict::kNotReproduced);
  c.rule = "reproduced if the worst off-axis error is below " + pct(100 * kCouplingFraction) +
           " of the 0.2 rad pulse and below PID's";
  c.note = better ? "LADRC's coupling is " + cell(worst(kPid) / std::max(worst(kTdc), 1e-12), 3) +
                        " times smaller than PID's."
                  : "PID couples less than LADRC here; the paper's claim does not hold for our gains.";
  claims.push_back(c);
  return s;
}

// ---- Figure 8: hover with noise ------------------------------------------------------

Panel position_panel(const Flight& f, const std::string& title, double t0 = 0.0) {
  Panel p;
  p.title = title;
  p.xlabel = "t [s]";
  p.ylabel = "position [m]";
  p.key = "bottom right";
  const char* names[3] = {"x", "y", "z"};
  const std::vector<double> t = f.column("t");
  for (int k = 0; k < 3; ++k) {
    p.series.push_back(reference("", t, f.column(std::string(names[k]) + "_ref"), kAxisColour[k]));
    p.series.push_back(line(names[k], t, f.column(names[k]), kAxisColour[k]));
  }
  if (t0 > 0.0) p.xmin = t0, p.xmax = t.empty() ? t0 + 1 : t.back();
  return p;
}

FigureSection figure8(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 8: hover at (2, -2, 1) with 5 % noise";
  Figure& f = s.figure;
  f.stem = "fig08_hover_noise";
  f.title = "Fig. 8 - from rest at the origin to hover at (2, -2, 1) m, 5 % measurement noise (true positions drawn)";
  f.columns = 2;
  f.width = 1300;
  f.height = 500;
  const Flight& tdc = book.get(id("hover_noise", kTdc));
  const Flight& plain = book.get(id("hover_noise", kLadrc));
  const Flight& pid = book.get(id("hover_noise", kPid));
  Panel a = position_panel(tdc, "(a) LADRC + TDC (dashed: references)");
  Panel b = position_panel(pid, "(b) PID (dashed: references)");
  b.column = 1;
  a.ymin = b.ymin = -2.6;
  a.ymax = b.ymax = 2.6;
  f.panels = {a, b};

  const Flight* flights[3] = {&tdc, &plain, &pid};
  double worst_overshoot[3], rms_late[3], settle[3];
  std::vector<std::vector<std::string>> rows;
  for (int v = 0; v < 3; ++v) {
    const Flight& fl = *flights[v];
    worst_overshoot[v] = 0.0;
    settle[v] = 0.0;
    std::string per_axis, settle_axis;
    for (simulation::Channel ch : {simulation::Channel::kX, simulation::Channel::kY, simulation::Channel::kZ}) {
      const auto& m = channel(fl, ch);
      worst_overshoot[v] = std::max(worst_overshoot[v], m.overshoot_percent);
      settle[v] = std::max(settle[v], m.settled ? m.settling_time : INFINITY);
      per_axis += (per_axis.empty() ? "" : " / ") + cell(m.overshoot_percent, 3);
      settle_axis +=
          (settle_axis.empty() ? "" : " / ") + (m.settled ? cell(m.settling_time, 3) : std::string("unsettled"));
    }
    rms_late[v] = rms_from(fl.column("t"), position_error(fl), 10.0);
    rows.push_back({kVariants[v].label, per_axis, settle_axis, mm(rms_late[v]), cell(total_iae(fl), 4)});
  }
  std::ostringstream md;
  md << "`paper_hover_noise.json`: noise sigma 0.1 m on x and y (5 % of the 2 m step), 0.05 m on z, 0.05 m/s on the "
        "velocities, 0.005 rad on the angles (docs/scenarios.md). The curves are the true positions; settling uses a "
        "2 % band of the step, which the noise alone may keep a flight from entering.\n\n";
  md << markdown_table(
      {"controller", "overshoot x / y / z [%]", "settling x / y / z [s]", "RMS |r - p| over [10, 20] s", "IAE x+y+z+ψ"},
      rows);
  md << "\n"
     << commands_block(book, {id("hover_noise", kTdc), id("hover_noise", kLadrc), id("hover_noise", kPid)},
                       in.gains_argument);
  s.markdown = md.str();

  ClaimRow c;
  c.figure = "Fig. 8";
  c.claim = "hover with noise: fast response, small overshoot, robust to the noise (better than PID)";
  c.paper = "curves only";
  for (int v = 0; v < 3; ++v) {
    std::string text = "overshoot ≤ " + pct(worst_overshoot[v]) + ", hover RMS " + mm(rms_late[v]);
    (v == kTdc ? c.ladrc_tdc : v == kLadrc ? c.ladrc : c.pid) = text;
  }
  const bool less_overshoot = worst_overshoot[kTdc] <= worst_overshoot[kPid];
  const bool less_noise = rms_late[kTdc] <= rms_late[kPid];
  c.verdict = less_overshoot && less_noise
                  ? Verdict::kReproduced
                  : (less_overshoot || less_noise ? Verdict::kPartly : Verdict::kNotReproduced);
  c.rule = "reproduced if LADRC + TDC has no more overshoot and no larger hover error under noise than PID";
  c.note =
      std::string(less_overshoot ? "" : "PID overshoots less. ") +
      (less_noise ? "" : "PID holds the hover closer under noise. ") +
      "The noise scales are our choice (the paper gives none); the TDC adds thrust noise (docs/fault_tolerance.md).";
  claims.push_back(c);
  return s;
}

// ---- Figure 9: yaw disturbance rejection and the ESO ---------------------------------

FigureSection figure9(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 9: yaw disturbance rejection and the ESO's total-disturbance estimate";
  Figure& f = s.figure;
  f.stem = "fig09_disturbance";
  f.title =
      "Fig. 9 - yaw step to 0.5 rad at 1 s, 3 rad/s² yaw disturbance pulse over [8, 8.5] s, 5 % noise on measured yaw";
  f.rows = 2;
  f.columns = 2;
  f.width = 1300;
  f.height = 900;
  const Flight& tdc = book.get(id("disturbance", kTdc));
  const Flight& plain = book.get(id("disturbance", kLadrc));
  const Flight& pid = book.get(id("disturbance", kPid));
  const Flight* flights[3] = {&tdc, &plain, &pid};
  const std::vector<double> t = tdc.column("t");
  constexpr double kOnset = 8.0, kEnd = 15.0;

  Panel a;
  a.title = "(a) yaw (true state)";
  a.xlabel = "t [s]";
  a.ylabel = "yaw ψ [rad]";
  a.key = "bottom right";
  a.series.push_back(reference("reference ψ_ref", t, tdc.column("psi_ref")));
  for (int v : {kPid, kLadrc, kTdc})
    a.series.push_back(
        line(kVariants[v].label, flights[v]->column("t"), flights[v]->column("psi"), kVariants[v].colour));
  a.vertical_markers = {kOnset};
  a.ymin = -0.05;
  a.ymax = 0.75;
  Panel b;
  b.column = 1;
  b.title = "(b) yaw error ψ_ref - ψ (dotted: ±0.07 rad; dashed: onset, onset + 2 s)";
  b.xlabel = "t [s]";
  b.ylabel = "yaw error [rad]";
  b.xmin = 6.0;
  b.xmax = kEnd;
  for (int v : {kPid, kLadrc, kTdc}) {
    b.series.push_back(line(kVariants[v].label, flights[v]->column("t"),
                            minus(flights[v]->column("psi_ref"), flights[v]->column("psi")), kVariants[v].colour));
  }
  b.series.push_back(hline("±0.07 rad (the paper's bound)", 6.0, kEnd, 0.07));
  b.series.push_back(hline("", 6.0, kEnd, -0.07));
  b.vertical_markers = {kOnset, kOnset + 2.0};

  // The ESO panel: the yaw observer's z3 beside the true total disturbance of its model.
  const double b0 = in.tuned->ladrc[control::loop_index(control::Loop::kPsi)].b0;
  const double ts = tdc.plant.sample_time;
  const double w0 = in.tuned->ladrc[control::loop_index(control::Loop::kPsi)].w0;
  auto f_true = [&](const Flight& fl) { return true_total_disturbance(fl.column("dpsi"), fl.column("Uc4"), b0, ts); };
  // What an exact observer with these poles would report: f_true through w0^3/(s+w0)^3.
  auto f_seen = [&](const Flight& fl) { return observer_view(f_true(fl), w0, ts); };
  Panel c;
  c.row = 1;
  c.column_span = 2;
  c.title =
      "(c) yaw total disturbance f of the ESO's model ψ'' = f + b0·u: estimate z3 (solid), true f seen through the "
      "observer's poles (dashed)";
  c.xlabel = "t [s]";
  c.ylabel = "f [rad/s²]";
  c.xmin = 6.0;
  c.xmax = 12.0;
  c.series.push_back(line("ESO estimate z3, LADRC (no TDC)", plain.column("t"), plain.column("f_psi"), kGreen, 1, 1.8));
  c.series.push_back(reference("true f, LADRC (no TDC)", t, f_seen(plain), kBlack));
  c.series.push_back(line("ESO estimate z3, LADRC + TDC", tdc.column("t"), tdc.column("f_psi"), kBlue, 1, 1.2));
  c.series.push_back(reference("true f, LADRC + TDC", t, f_seen(tdc), kGrey));
  c.vertical_markers = {kOnset, kOnset + 0.5};
  f.panels = {a, b, c};

  // Numbers: band = the error the noise already causes before the disturbance (max over
  // [5, 8) s, at least 2 % of the step); recovery = back within that band for good.
  RecoveryFigure rec[3];
  double band[3];
  std::vector<std::vector<std::string>> rows;
  for (int v = 0; v < 3; ++v) {
    const Flight& fl = *flights[v];
    const std::vector<double> tv = fl.column("t");
    const std::vector<double> e = minus(fl.column("psi_ref"), fl.column("psi"));
    band[v] = std::max(0.02 * 0.5, max_abs_in_window(tv, e, 5.0, kOnset));
    rec[v] = recovery_after(tv, e, kOnset, band[v]);
    rows.push_back({kVariants[v].label, cell(band[v], 3), cell(rec[v].peak, 3), cell(rec[v].peak_time - kOnset, 3),
                    rec[v].recovered ? cell(rec[v].time, 3) : std::string("never")});
  }
  const double pulse = 3.0;
  double eso_rms[2], eso_raw_rms[2];
  for (int v : {kTdc, kLadrc}) {
    const std::vector<double> fh = flights[v]->column("f_psi");
    for (int raw = 0; raw < 2; ++raw) {
      const std::vector<double> ft = raw ? f_true(*flights[v]) : f_seen(*flights[v]);
      std::vector<double> diff;
      for (std::size_t k = 0; k < fh.size() && k < ft.size(); ++k) {
        if (t[k] >= kOnset - 0.5 && t[k] < kOnset + 2.0 && std::isfinite(ft[k])) diff.push_back(fh[k] - ft[k]);
      }
      double sq = 0.0;
      for (double d : diff) sq += d * d;
      (raw ? eso_raw_rms[v] : eso_rms[v]) = diff.empty() ? NAN : std::sqrt(sq / static_cast<double>(diff.size()));
    }
  }
  std::ostringstream md;
  md << "`paper_disturbance.json`. The disturbance is W3 = 3 rad/s² on the yaw acceleration over [8, 8.5] s; 5 % "
        "noise (sigma 0.025 rad) on the measured yaw only. **Band**: the largest yaw error over [5, 8) s, before the "
        "disturbance (noise alone), at least 0.01 rad (2 % of the step); **recovery**: from the onset until the error "
        "stays within the band to the end. **True total disturbance** (panel c): in the yaw ESO's model "
        "ψ'' = f + b0·u, f_true(k) = (dψ(k+1) - dψ(k))/Ts - b0·u(k), from the true yaw rate of the trace (the exact "
        "mean acceleration over the period, whatever causes it: W3, coupling, rotor clamping, the b0 mismatch) and "
        "the command u = Uc4 the loop issued; b0 = "
     << cell(b0, 4) << " (the gains under test; the nominal 1/Jz is " << cell(1.0 / tdc.plant.inertia_z, 4)
     << "). Raw f_true is dominated by (1/Jz - b0)·u with a noisy u, far faster than any observer can follow; "
        "an observer with all poles at w0 = "
     << cell(w0, 4)
     << " rad/s reports at best f_true filtered by "
        "w0³/(s + w0)³ (the ESO's transfer from f to z3), delayed one period (z3(k) has seen the period ending at "
        "k). Panel (c) draws that, as the dashed \"true f\". With the TDC on, the processor cancels most of W3 "
        "before the ESO sees it, so its f is smaller.\n\n";
  md << markdown_table({"controller", "band [rad]", "peak error after onset [rad]", "peak at [s after onset]",
                        "back within band [s after onset]"},
                       rows);
  md << "\nESO vs true f (as seen through the observer's poles) over [7.5, 10) s: RMS difference "
     << cell(eso_rms[kLadrc], 3) << " rad/s² (LADRC), " << cell(eso_rms[kTdc], 3)
     << " rad/s² (LADRC + TDC), against a 3 rad/s² pulse: what "
        "remains is the 5 % yaw measurement noise passed through the observer.\n\n";
  md << commands_block(book, {id("disturbance", kTdc), id("disturbance", kLadrc), id("disturbance", kPid)},
                       in.gains_argument);
  s.markdown = md.str();

  ClaimRow r1;
  r1.figure = "Fig. 9";
  r1.claim = "after the disturbance the yaw returns to a stable state within 2 s";
  r1.paper = "≤ 2 s";
  auto recovery_text = [&](int v) { return rec[v].recovered ? cell(rec[v].time, 3) + " s" : std::string("never"); };
  r1.ladrc_tdc = recovery_text(kTdc);
  r1.ladrc = recovery_text(kLadrc);
  r1.pid = recovery_text(kPid);
  r1.verdict = rec[kTdc].recovered ? at_most(rec[kTdc].time, 2.0, 1.0) : Verdict::kNotReproduced;
  r1.rule = "reproduced if back within the pre-disturbance noise band ≤ 2 s after the onset; partly if ≤ 3 s";
  r1.note = "Band " + cell(band[kTdc], 3) +
            " rad. The paper's disturbance size and its 'stable' criterion are not given; "
            "ours is 3 rad/s² for 0.5 s and the noise band.";
  claims.push_back(r1);
  ClaimRow r2;
  r2.figure = "Fig. 9";
  r2.claim = "the yaw error stays below 0.07 rad under the disturbance";
  r2.paper = "< 0.07 rad";
  r2.ladrc_tdc = cell(rec[kTdc].peak, 3) + " rad";
  r2.ladrc = cell(rec[kLadrc].peak, 3) + " rad";
  r2.pid = cell(rec[kPid].peak, 3) + " rad";
  r2.verdict = at_most(rec[kTdc].peak, 0.07, 0.01);
  r2.rule = "reproduced if the peak |ψ_ref - ψ| from the onset on is ≤ 0.07 rad; partly if ≤ 0.08";
  r2.note =
      "The peak scales with the disturbance, whose size the paper does not give: with ours (3 rad/s², 0.5 s) "
      "the bound is a statement about our scenario, not a reproduction of theirs.";
  claims.push_back(r2);
  ClaimRow r3;
  r3.figure = "Fig. 9";
  r3.claim = "LADRC rejects the disturbance better than PID";
  r3.paper = "curves only";
  r3.ladrc_tdc = "peak " + cell(rec[kTdc].peak, 3) + " rad, back in " + recovery_text(kTdc);
  r3.ladrc = "peak " + cell(rec[kLadrc].peak, 3) + " rad, back in " + recovery_text(kLadrc);
  r3.pid = "peak " + cell(rec[kPid].peak, 3) + " rad, back in " + recovery_text(kPid);
  const bool lower = rec[kTdc].peak < rec[kPid].peak;
  const bool sooner = rec[kTdc].recovered && (!rec[kPid].recovered || rec[kTdc].time <= rec[kPid].time);
  r3.verdict = lower && sooner ? Verdict::kReproduced : (lower || sooner ? Verdict::kPartly : Verdict::kNotReproduced);
  r3.rule = "reproduced if LADRC + TDC has the smaller peak error and recovers no later than PID";
  r3.note = "Our PID is hand-picked, not tuned: any LADRC-vs-PID comparison favours the tuned controller.";
  claims.push_back(r3);
  ClaimRow r4;
  r4.figure = "Fig. 9(c)";
  r4.claim = "the LESO estimates the total disturbance";
  r4.paper = "curve only";
  r4.ladrc_tdc =
      "RMS(z3 - f_true) " + cell(eso_rms[kTdc], 3) + " rad/s² (against raw f_true: " + cell(eso_raw_rms[kTdc], 3) + ")";
  r4.ladrc = "RMS(z3 - f_true) " + cell(eso_rms[kLadrc], 3) + " rad/s² (raw: " + cell(eso_raw_rms[kLadrc], 3) + ")";
  r4.pid = "no observer";
  r4.verdict = at_most(eso_rms[kLadrc], 0.3 * pulse, 0.2 * pulse);
  r4.rule =
      "reproduced if the RMS of z3 - f_true (filtered by w0³/(s + w0)³) over [7.5, 10) s is ≤ 30 % of the 3 rad/s² "
      "pulse (plain LADRC, "
      "whose ESO carries the whole disturbance); partly if ≤ 50 %";
  r4.note =
      "Compared with the true f filtered by the observer's own poles (an exact observer's view), so the residual is "
      "the yaw measurement noise passed through the observer, not its lag. Against the raw, "
      "unfiltered f_true (in brackets) the error is as large as the pulse: the raw f is dominated by (1/Jz - b0)·u "
      "with a noisy command u, which no observer of this bandwidth can follow (and the figure shows).";
  claims.push_back(r4);
  return s;
}

// ---- Figure 10: mass +30 %, inertia -30 %, gains unchanged ----------------------------

FigureSection figure10(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 10: yaw with mass +30 % and inertia -30 %, gains unchanged";
  Figure& f = s.figure;
  f.stem = "fig10_parameter_robustness";
  f.title =
      "Fig. 10 - yaw step of 0.5 rad at 1 s on the nominal plant, mass +30 % and inertia -30 % (controllers keep the "
      "nominal model)";
  f.rows = 2;
  f.columns = 2;
  f.width = 1300;
  f.height = 900;
  const char* plants[3] = {"yaw_nominal", "mass_plus30", "inertia_minus30"};
  const char* plant_labels[3] = {"nominal", "mass +30 %", "inertia -30 %"};
  const char* plant_colours[3] = {kBlack, kOrange, "#7b3fb5"};
  const int dashes[3] = {1, 1, 1};
  auto panel = [&](int v, const std::string& title, int column) {
    Panel p;
    p.title = title;
    p.column = column;
    p.xlabel = "t [s]";
    p.ylabel = "yaw ψ [rad]";
    p.key = "bottom right";
    const Flight& nominal = book.get(id(plants[0], v));
    p.series.push_back(reference("reference ψ_ref", nominal.column("t"), nominal.column("psi_ref"), kGrey));
    for (int k = 0; k < 3; ++k) {
      const Flight& fl = book.get(id(plants[k], v));
      p.series.push_back(
          line(plant_labels[k], fl.column("t"), fl.column("psi"), plant_colours[k], dashes[k], k == 0 ? 2.6 : 1.5));
    }
    p.ymin = -0.05;
    p.ymax = 0.7;
    return p;
  };
  Panel a = panel(kTdc, "(a) LADRC + TDC", 0);
  Panel b = panel(kPid, "(b) PID", 1);
  Panel c;
  c.row = 1;
  c.column_span = 2;
  c.title = "(c) difference from the nominal plant's yaw, ψ_varied - ψ_nominal (dotted: ±2 % of the step)";
  c.xlabel = "t [s]";
  c.ylabel = "Δψ [rad]";
  double diff[3][2];  // [variant][mass, inertia]
  for (int v : {kTdc, kLadrc, kPid}) {
    const Flight& nominal = book.get(id(plants[0], v));
    for (int k = 1; k < 3; ++k) {
      const Flight& fl = book.get(id(plants[k], v));
      diff[v][k - 1] = max_abs_difference(fl.column("psi"), nominal.column("psi"));
      c.series.push_back(line(std::string(kVariants[v].label) + ", " + plant_labels[k], fl.column("t"),
                              minus(fl.column("psi"), nominal.column("psi")), kVariants[v].colour, 1,
                              k == 1 ? 1.8 : 1.1));
    }
  }
  c.series.back().style.dash = 1;
  // The inertia curves are thinner than the mass ones; the legend says which is which.
  c.series.push_back(hline("±2 % of the step", 0.0, 10.0, kCoincideFraction * 0.5));
  c.series.push_back(hline("", 0.0, 10.0, -kCoincideFraction * 0.5));
  f.panels = {a, b, c};

  std::vector<std::vector<std::string>> rows;
  for (int v = 0; v < 3; ++v) {
    rows.push_back({kVariants[v].label, cell(diff[v][0], 3) + " (" + pct(100 * diff[v][0] / 0.5) + ")",
                    cell(diff[v][1], 3) + " (" + pct(100 * diff[v][1] / 0.5) + ")"});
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
     << commands_block(book, {id("mass_plus30", kTdc), id("inertia_minus30", kTdc), id("yaw_nominal", kTdc)},
                       in.gains_argument);
  s.markdown = md.str();

  for (int k = 0; k < 2; ++k) {
    ClaimRow c2;
    c2.figure = "Fig. 10";
    c2.claim = std::string("with the ") + (k == 0 ? "mass +30 %" : "inertia -30 %") +
               " and unchanged gains the yaw curve coincides with the nominal one";
    c2.paper = "'basically coincide'";
    auto text = [&](int v) { return "max |Δψ| " + cell(diff[v][k], 3) + " rad (" + pct(100 * diff[v][k] / 0.5) + ")"; };
    c2.ladrc_tdc = text(kTdc);
    c2.ladrc = text(kLadrc);
    c2.pid = text(kPid);
    c2.verdict = at_most(diff[kTdc][k], kCoincideFraction * 0.5, (kCoincidePartlyFraction - kCoincideFraction) * 0.5);
    c2.rule = "reproduced if max |Δψ| ≤ 2 % of the 0.5 rad step; partly if ≤ 5 %";
    const bool tdc_ok = diff[kTdc][k] <= kCoincideFraction * 0.5;
    const bool plain_ok = diff[kLadrc][k] <= kCoincideFraction * 0.5;
    c2.note = tdc_ok && !plain_ok ? "Plain LADRC differs by " + pct(100 * diff[kLadrc][k] / 0.5) +
                                        " of the step: the TDC, not the ESO alone, makes the curves coincide. "
              : tdc_ok ? std::string("Plain LADRC coincides as well: the ESO alone absorbs the variation. ")
                       : "Neither LADRC variant coincides (the difference is " + pct(100 * diff[kTdc][k] / 0.5) +
                             " of the step with TDC, " + pct(100 * diff[kLadrc][k] / 0.5) +
                             " without) and PID differs less (" + pct(100 * diff[kPid][k] / 0.5) + "). ";
    const Flight& nominal = book.get(id("yaw_nominal", kTdc));
    const Flight& varied = book.get(id(plants[k + 1], kTdc));
    c2.note +=
        std::string("The differences sit in the first second of the step (panel c), where the tuned yaw loop (wc ") +
        cell(in.tuned->ladrc[control::loop_index(control::Loop::kPsi)].wc, 3) + " rad/s) acts hardest " +
        "(saturated periods with TDC: nominal " + pct(100 * nominal.metrics.saturation_fraction) + ", varied " +
        pct(100 * varied.metrics.saturation_fraction) + "). ";
    c2.note +=
        k == 0
            ? "Mass enters yaw only through the rotor limits: a heavier aircraft hovers at faster rotors, leaving less "
              "yaw-torque authority below w_max."
            : "Inertia -30 % makes the true yaw gain 1/Jz 43 % larger than the controller assumes, and the "
              "tuned b0 already differs from the nominal 1/Jz.";
    claims.push_back(c2);
  }
  return s;
}

// ---- Figure 11: 20 % loss of rotor 1 at 20 s in hover --------------------------------

FigureSection figure11(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 11: 20 % loss of rotor 1 at 20 s in hover, 5 % noise";
  Figure& f = s.figure;
  f.stem = "fig11_rotor_fault";
  f.title = "Fig. 11 - hover at (2, -2, 1) m, rotor 1 at 80 % from 20 s (dashed grey line), 5 % noise";
  f.rows = 3;
  f.columns = 2;
  f.width = 1300;
  f.height = 1150;
  constexpr double kFault = 20.0;
  const Flight& tdc = book.get(id("rotor_fault", kTdc));
  const Flight& pid = book.get(id("rotor_fault", kPid));
  Panel a = position_panel(tdc, "(a) position, LADRC + TDC (dashed: references)", 15.0);
  Panel b = position_panel(pid, "(b) position, PID (dashed: references)", 15.0);
  b.column = 1;
  a.ymin = b.ymin = -2.5;
  a.ymax = b.ymax = 2.5;
  a.vertical_markers = b.vertical_markers = {kFault};
  a.key = b.key = "center right";
  // Angles only: in position mode the setpoints come from the velocity loops and carry
  // their noise, which would hide the angles.
  Panel c = attitude_panel(tdc, "(c) attitude, LADRC + TDC", false, false);
  Panel d = attitude_panel(pid, "(d) attitude, PID", false, false);
  c.row = d.row = 1;
  d.column = 1;
  c.xmin = d.xmin = 15.0;
  c.xmax = d.xmax = 40.0;
  double extent = 0.02;
  for (const Flight* fl : {&tdc, &pid}) {
    const std::vector<double> tt = fl->column("t");
    for (const char* angle : {"phi", "theta", "psi"})
      extent = std::max(extent, max_abs_in_window(tt, fl->column(angle), 15.0, 40.0));
  }
  c.ymin = d.ymin = -1.1 * extent;
  c.ymax = d.ymax = 1.1 * extent;
  c.key = d.key = "top right";
  c.vertical_markers = d.vertical_markers = {kFault};
  Panel e;
  e.row = 2;
  e.column_span = 2;
  e.title =
      "(e) fault-induced deviation |p_faulty - p_healthy| (same noise, fault removed); dotted: 5 mm; dashed: fault, "
      "fault + 8 s";
  e.xlabel = "t [s]";
  e.ylabel = "deviation [mm] (log scale)";
  e.log_y = true;
  e.ymin = 0.1;
  e.ymax = 1000.0;
  e.xmin = 15.0;
  e.xmax = 40.0;
  e.vertical_markers = {kFault, kFault + 8.0};
  RecoveryFigure rec[3], band_rec[3], noise_rec[3];
  double band[3], noise_rms[3];
  for (int v : {kPid, kLadrc, kTdc}) {
    const Flight& faulty = book.get(id("rotor_fault", v));
    const Flight& healthy = book.get(id("rotor_fault", v, "healthy"));
    const std::vector<double> t = faulty.column("t");
    const std::vector<double> dev = fault_deviation(faulty, healthy);
    e.series.push_back(line(kVariants[v].label, t, scaled(dev, 1000.0), kVariants[v].colour));
    rec[v] = recovery_after(t, dev, kFault, kFaultThreshold);
    const std::vector<double> err = position_error(faulty);
    band[v] = max_abs_in_window(t, err, kFault - 5.0, kFault);
    band_rec[v] = recovery_after(t, err, kFault, band[v]);
    // The error the noise already causes in this flight: once the fault adds less than
    // that, the aircraft is back to the flight it had before the fault.
    std::vector<double> before_t, before_e;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= kFault - 5.0 && t[i] < kFault) before_t.push_back(t[i]), before_e.push_back(err[i]);
    }
    noise_rms[v] = std::max(kFaultThreshold, rms_from(before_t, before_e, kFault - 5.0));
    noise_rec[v] = recovery_after(t, dev, kFault, noise_rms[v]);
  }
  e.series.push_back(hline("5 mm", 15.0, 40.0, 1000.0 * kFaultThreshold));
  f.panels = {a, b, c, d, e};

  std::vector<std::vector<std::string>> rows;
  for (int v = 0; v < 3; ++v) {
    rows.push_back({kVariants[v].label, mm(rec[v].peak), cell(rec[v].peak_time - kFault, 3),
                    rec[v].recovered ? cell(rec[v].time, 3) : std::string("never"), mm(band[v]),
                    band_rec[v].recovered ? cell(band_rec[v].time, 3) : std::string("never")});
  }
  std::ostringstream md;
  md << "`paper_rotor_fault.json`. Under 5 % noise the position error before the fault is already centimetres, "
        "larger than what a 20 % loss does to a well-tuned loop, so the fault's effect is isolated as in "
        "`scripts/fault_effect.py`: the same scenario is flown with its `faults` removed (same name, hence the same "
        "noise) and the two true positions are subtracted. **Recovery**: time after the fault from which that "
        "deviation stays below 5 mm. The pre-fault band figures (largest |r - p| over [15, 20) s, and when the error "
        "is back within it for good) are given too; they measure the noise as much as the fault.\n\n";
  for (int v = 0; v < 3; ++v) {
    rows[v].insert(rows[v].begin() + 4, mm(noise_rms[v]));
    rows[v].insert(rows[v].begin() + 5, noise_rec[v].recovered ? cell(noise_rec[v].time, 3) : std::string("never"));
  }
  md << markdown_table({"controller", "peak fault-induced deviation", "peak at [s after fault]",
                        "below 5 mm for good after [s]", "pre-fault RMS error (noise)", "below it for good after [s]",
                        "pre-fault band (max)", "back within band after [s]"},
                       rows);
  md << "\n"
     << commands_block(book, {id("rotor_fault", kTdc), id("rotor_fault", kTdc, "healthy"), id("rotor_fault", kPid)},
                       in.gains_argument);
  s.markdown = md.str();

  ClaimRow c1;
  c1.figure = "Fig. 11";
  c1.claim = "after the rotor fault, fault-tolerant control reaches stable flight within 8 s";
  c1.paper = "≤ 8 s";
  auto text = [&](int v) {
    const std::string back = !noise_rec[v].recovered    ? std::string("never")
                             : noise_rec[v].time == 0.0 ? std::string("0 s: never above the noise level")
                                                        : cell(noise_rec[v].time, 3) + " s";
    return back + " (peak " + mm(rec[v].peak) +
           "; below 5 mm: " + (rec[v].recovered ? cell(rec[v].time, 3) + " s" : std::string("never")) + ")";
  };
  c1.ladrc_tdc = text(kTdc);
  c1.ladrc = text(kLadrc);
  c1.pid = text(kPid);
  c1.verdict = noise_rec[kTdc].recovered ? at_most(noise_rec[kTdc].time, 8.0, 2.0) : Verdict::kNotReproduced;
  c1.rule =
      "reproduced if the fault-induced deviation stays below the flight's pre-fault RMS position error (the noise "
      "level, at least 5 mm) from ≤ 8 s after the fault on; partly if ≤ 10 s";
  c1.note =
      "The paper's 'stable' criterion is not given. The stricter 5 mm rule of docs/fault_tolerance.md is shown in "
      "brackets: with these gains the faulty and healthy twins keep differing by several mm for good, because "
      "the same noise meets saturated rotors differently, so that rule never passes. The pre-fault band rule gives " +
      (band_rec[kTdc].recovered ? cell(band_rec[kTdc].time, 3) + " s" : std::string("never")) + " for LADRC + TDC.";
  claims.push_back(c1);
  return s;
}

// ---- Figure 12: the ellipse with and without fault tolerance -------------------------

FigureSection figure12(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 12: the ellipse (4.1) with and without fault tolerance";
  Figure& f = s.figure;
  f.stem = "fig12_ellipse_fault";
  f.title = "Fig. 12 - ellipse x = 12 sin 0.5t, y = 6 cos 0.5t, z = 10 m; rotor 1 at 80 % from 20 s; 5 % noise";
  f.rows = 2;
  f.columns = 2;
  f.width = 1300;
  f.height = 950;
  constexpr double kFault = 20.0;
  const Flight& tdc = book.get(id("ellipse_fault", kTdc));
  Panel a;
  a.title = "(a) flight path, x-y plane (dashed: the reference ellipse)";
  a.xlabel = "x [m]";
  a.ylabel = "y [m]";
  a.equal_axes = true;
  a.key = "center center";
  a.series.push_back(reference("reference", tdc.column("x_ref"), tdc.column("y_ref")));
  for (int v : {kPid, kLadrc, kTdc}) {
    const Flight& fl = book.get(id("ellipse_fault", v));
    a.series.push_back(line(v == kLadrc ? "LADRC without fault tolerance" : kVariants[v].label, fl.column("x"),
                            fl.column("y"), kVariants[v].colour, 1, 1.3));
  }
  Panel b;
  b.column = 1;
  b.title = "(b) tracking error |r - p| (dashed: the fault)";
  b.xlabel = "t [s]";
  b.ylabel = "|r - p| [m]";
  b.vertical_markers = {kFault};
  b.key = "top right";
  Panel c;
  c.row = 1;
  c.column_span = 2;
  c.title = "(c) fault-induced deviation |p_faulty - p_healthy| (same noise, fault removed)";
  c.xlabel = "t [s]";
  c.ylabel = "deviation [mm] (log scale)";
  c.log_y = true;
  c.ymin = 0.1;
  c.ymax = 1000.0;
  c.xmin = 15.0;
  c.xmax = 40.0;
  c.vertical_markers = {kFault};
  double peak[3], rms_dev[3], rms_track[3];
  for (int v : {kPid, kLadrc, kTdc}) {
    const Flight& faulty = book.get(id("ellipse_fault", v));
    const Flight& healthy = book.get(id("ellipse_fault", v, "healthy"));
    const std::vector<double> t = faulty.column("t");
    const std::vector<double> err = position_error(faulty);
    const std::vector<double> d = fault_deviation(faulty, healthy);
    b.series.push_back(
        line(v == kLadrc ? "LADRC without fault tolerance" : kVariants[v].label, t, err, kVariants[v].colour));
    c.series.push_back(line(v == kLadrc ? "LADRC without fault tolerance" : kVariants[v].label, t, scaled(d, 1000.0),
                            kVariants[v].colour));
    const RecoveryFigure r = recovery_after(t, d, kFault, kFaultThreshold);
    peak[v] = r.peak;
    rms_dev[v] = rms_from(t, d, kFault);
    rms_track[v] = rms_from(t, err, kFault);
  }
  f.panels = {a, b, c};

  std::vector<std::vector<std::string>> rows;
  for (int v = 0; v < 3; ++v) {
    rows.push_back({v == kLadrc ? "LADRC without fault tolerance" : kVariants[v].label, cell(rms_track[v], 3),
                    mm(peak[v]), mm(rms_dev[v])});
  }
  std::ostringstream md;
  md << "`paper_ellipse_fault.json`. The paper's Fig. 12 compares LADRC with fault tolerance (blue) and without "
        "(green); PID is added in red. Panel (b) is the whole tracking error (mostly the position loops' lag on a "
        "6 m/s path), panel (c) what the fault adds to it.\n\n";
  md << markdown_table(
      {"controller", "RMS |r - p| after the fault [m]", "peak fault-induced deviation", "RMS fault-induced deviation"},
      rows);
  md << "\n"
     << commands_block(book, {id("ellipse_fault", kTdc), id("ellipse_fault", kLadrc), id("ellipse_fault", kPid)},
                       in.gains_argument);
  s.markdown = md.str();

  ClaimRow c1;
  c1.figure = "Fig. 12";
  c1.claim = "with fault tolerance the ellipse is tracked accurately despite the fault, better than without";
  c1.paper = "curves only";
  auto text = [&](int v) { return "RMS error " + cell(rms_track[v], 3) + " m; fault adds ≤ " + mm(peak[v]); };
  c1.ladrc_tdc = text(kTdc);
  c1.ladrc = text(kLadrc);
  c1.pid = text(kPid);
  const bool smaller = peak[kTdc] < peak[kLadrc];
  const bool not_worse = rms_track[kTdc] <= rms_track[kLadrc] * 1.01;
  c1.verdict =
      smaller && not_worse ? Verdict::kReproduced : (smaller || not_worse ? Verdict::kPartly : Verdict::kNotReproduced);
  c1.rule =
      "reproduced if the TDC shrinks the fault-induced deviation and the tracking error after the fault is no "
      "worse (within 1 %) than without it";
  c1.note =
      (smaller
           ? "The TDC divides the fault's peak effect by " + cell(peak[kLadrc] / std::max(peak[kTdc], 1e-12), 3) + "; "
           : "The TDC does not shrink the fault's effect here (peak " + mm(peak[kTdc]) + " with, " + mm(peak[kLadrc]) +
                 " without): with rotors saturated most of the time (see 'Read this first') it has no authority "
                 "left to cancel the deficit. ") +
      "The total tracking error is dominated by the position loops' lag, which the TDC does not change, so the "
      "two paths look alike at the scale of the ellipse: the fault's effect is millimetres.";
  claims.push_back(c1);
  return s;
}

// ---- Figure 13: the control inputs ---------------------------------------------------

FigureSection figure13(const FlightBook& book, const ReportInputs& in, std::vector<ClaimRow>& claims) {
  FigureSection s;
  s.heading = "Figure 13: the control inputs on the faulty ellipse";
  Figure& f = s.figure;
  f.stem = "fig13_control_inputs";
  f.title =
      "Fig. 13 - commands sent to the mixer U1..U4 on the faulty ellipse (rotor 1 at 80 % from 20 s, dashed line)";
  f.rows = 4;
  f.columns = 2;
  f.width = 1300;
  f.height = 1150;
  const char* names[4] = {"U1", "U2", "U3", "U4"};
  const char* labels[4] = {"thrust U1 [N]", "roll torque U2 [N m]", "pitch torque U3 [N m]", "yaw torque U4 [N m]"};
  const Flight* flights[2] = {&book.get(id("ellipse_fault", kTdc)), &book.get(id("ellipse_fault", kPid))};
  const int variants[2] = {kTdc, kPid};
  for (int col = 0; col < 2; ++col) {
    for (int k = 0; k < 4; ++k) {
      Panel p;
      p.row = k;
      p.column = col;
      p.title = std::string(col == 0 ? "(a) LADRC + TDC: " : "(b) PID: ") + names[k];
      p.xlabel = k == 3 ? "t [s]" : "";
      p.ylabel = labels[k];
      p.vertical_markers = {20.0};
      p.series.push_back(
          line("", flights[col]->column("t"), flights[col]->column(names[k]), kVariants[variants[col]].colour, 1, 1.0));
      // Same vertical range in both columns, so that the comparison is honest.
      double lo = INFINITY, hi = -INFINITY;
      for (const Flight* fl : flights) {
        for (double v : fl->column(names[k])) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
      const double pad = 0.05 * (hi - lo + 1e-9);
      p.ymin = lo - pad;
      p.ymax = hi + pad;
      f.panels.push_back(p);
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (int col = 0; col < 2; ++col) {
    const Flight& fl = *flights[col];
    const std::vector<double> t = fl.column("t");
    std::vector<std::string> r = {kVariants[variants[col]].label};
    for (int k = 0; k < 4; ++k) {
      // Spread of the command in the steady part before the fault: mostly noise.
      const std::vector<double> u = fl.column(names[k]);
      double mean = 0.0, sq = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] >= 10.0 && t[i] < 20.0) mean += u[i], ++n;
      }
      mean /= std::max(n, 1);
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] >= 10.0 && t[i] < 20.0) sq += (u[i] - mean) * (u[i] - mean);
      }
      r.push_back(cell(std::sqrt(sq / std::max(n, 1)), 3));
    }
    r.push_back(pct(100 * fl.metrics.saturation_fraction));
    r.push_back(cell(fl.metrics.effort, 3));
    rows.push_back(r);
  }
  std::ostringstream md;
  md << "The commands U1..U4 sent to the mixer (the fault processor's U_A for LADRC + TDC), as in the trace columns "
        "U1..U4. The standard deviations over [10, 20) s, before the fault, show how much of the measurement noise "
        "reaches the actuators.\n\n";
  md << markdown_table(
      {"controller", "sd U1 [N]", "sd U2 [N m]", "sd U3 [N m]", "sd U4 [N m]", "saturated periods", "effort [s]"},
      rows);
  md << "\n";
  s.markdown = md.str();

  ClaimRow c1;
  c1.figure = "Fig. 13";
  c1.claim = "the control inputs (shown, no number given)";
  c1.paper = "curves only";
  c1.ladrc_tdc = "sd U1 " + rows[0][1] + " N, saturated " + rows[0][5];
  c1.ladrc = "-";
  c1.pid = "sd U1 " + rows[1][1] + " N, saturated " + rows[1][5];
  c1.verdict = Verdict::kNotTested;
  c1.rule = "nothing to test: the paper states no property of the inputs";
  c1.note =
      "Shown for inspection; the TDC passes thrust noise of about m·sigma_dz/tau to U1 (docs/fault_tolerance.md).";
  claims.push_back(c1);
  (void)in;
  return s;
}

ClaimRow overall_claim(const FlightBook& book) {
  const char* experiments[] = {"attitude_steps",  "hover_noise", "disturbance",  "mass_plus30",
                               "inertia_minus30", "rotor_fault", "ellipse_fault"};
  int wins = 0, total = 0;
  std::string losses;
  for (const char* e : experiments) {
    ++total;
    const double tdc = total_iae(book.get(id(e, kTdc)));
    const double pid = total_iae(book.get(id(e, kPid)));
    if (tdc < pid)
      ++wins;
    else
      losses += (losses.empty() ? "" : ", ") + std::string(e) + " (" + cell(tdc, 3) + " vs " + cell(pid, 3) + ")";
  }
  int plain_wins = 0;
  for (const char* e : experiments) plain_wins += total_iae(book.get(id(e, kLadrc))) < total_iae(book.get(id(e, kPid)));
  ClaimRow c;
  c.figure = "Sec. 4, 5";
  c.claim = "LADRC (with TDC) performs better than PID, with or without faults";
  c.paper = "qualitative";
  c.ladrc_tdc = "lower IAE than PID in " + std::to_string(wins) + " of " + std::to_string(total) + " experiments";
  c.ladrc = "lower IAE than PID in " + std::to_string(plain_wins) + " of " + std::to_string(total);
  c.pid = "baseline";
  c.verdict = wins == total ? Verdict::kReproduced : (2 * wins > total ? Verdict::kPartly : Verdict::kNotReproduced);
  c.rule =
      "reproduced if LADRC + TDC has the lower total IAE of the tracked channels in every experiment; partly in a "
      "majority";
  c.note = (losses.empty() ? std::string("No exception. ") : "PID is better in: " + losses + ". ") +
           "Our PID baseline is hand-picked, not tuned, so this compares a tuned controller with an untuned one.";
  return c;
}

std::string definitions() {
  std::ostringstream md;
  md << "- **LADRC + TDC** is the paper's \"LADRC fault tolerant controller\": the tuned LADRC cascade with the "
        "time-delay-control fault processor between it and the mixer (default filter_tau 0.1 s, "
        "docs/fault_tolerance.md). **LADRC** is the same cascade without the processor (the gains were tuned that "
        "way: the paper job leaves the processor off). **PID** is the paper's baseline, the hand-picked PID set of "
        "`configs/gains/hand_picked.json` (the gains file's `pid` section when it has one), without the processor, as "
        "in the paper's Fig. 13(b).\n"
     << "- Every number is computed from the true states of the flights, one sample per control period (Ts = 0.01 s), "
        "the same numbers `ladrc-tune simulate --trace` writes; overshoot, rise and settling are the rollout metrics "
        "(docs/model.md), i.e. what `simulate` prints.\n"
     << "- **Verdicts**: *reproduced* when our number meets the rule in the row; *partly* when the qualitative claim "
        "holds but the number misses, or one of two conditions holds; *not reproduced* otherwise. The thresholds: "
        "overshoot within ±"
     << kOvershootTolerancePp << " pp; coupling below " << 100 * kCouplingFraction
     << " % of the pulse; curves coincide when max |Δψ| ≤ " << 100 * kCoincideFraction
     << " % of the step; fault recovery when the fault-induced deviation is below " << 1000 * kFaultThreshold
     << " mm for good.\n";
  return md.str();
}

}  // namespace

std::vector<double> true_total_disturbance(const std::vector<double>& rate, const std::vector<double>& command,
                                           double b0, double ts) {
  const std::size_t n = std::min(rate.size(), command.size());
  std::vector<double> f(n, std::nan(""));
  for (std::size_t k = 0; k + 1 < n; ++k) f[k] = (rate[k + 1] - rate[k]) / ts - b0 * command[k];
  return f;
}

std::vector<double> observer_view(const std::vector<double>& f, double w0, double ts) {
  // Three first-order lags with the observer's z-plane pole beta = exp(-w0 Ts) (DESIGN.md:
  // ZOH ESO poles at beta), unit DC gain, fed with the previous period's value.
  const double beta = std::exp(-w0 * ts);
  std::vector<double> out(f.size(), std::nan(""));
  double s1 = 0.0, s2 = 0.0, s3 = 0.0;
  bool primed = false;
  double last = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const double in = k == 0 ? f[0] : f[k - 1];
    if (std::isfinite(in)) last = in;
    if (!primed) {
      if (!std::isfinite(in)) continue;
      s1 = s2 = s3 = in;
      primed = true;
    }
    s1 = beta * s1 + (1.0 - beta) * last;
    s2 = beta * s2 + (1.0 - beta) * s1;
    s3 = beta * s3 + (1.0 - beta) * s2;
    out[k] = s3;
  }
  return out;
}

ReportContent build_report(const ReportInputs& in) {
  if (in.tuned == nullptr || in.initial == nullptr) throw std::logic_error("build_report: gains missing");
  FlightBook book;
  struct Experiment {
    const char* key;
    const char* scenario;
    bool remove_variation;
    bool healthy_twin;
  };
  const Experiment experiments[] = {{"attitude_steps", "paper_attitude_steps", false, false},
                                    {"hover_noise", "paper_hover_noise", false, false},
                                    {"disturbance", "paper_disturbance", false, false},
                                    {"yaw_nominal", "paper_mass_plus30", true, false},
                                    {"mass_plus30", "paper_mass_plus30", false, false},
                                    {"inertia_minus30", "paper_inertia_minus30", false, false},
                                    {"rotor_fault", "paper_rotor_fault", false, true},
                                    {"ellipse_fault", "paper_ellipse_fault", false, true}};
  for (const Experiment& e : experiments) {
    for (int v = 0; v < 3; ++v) {
      FlightSpec spec;
      spec.scenario = e.scenario;
      spec.controller = kVariants[v].controller;
      spec.fault_processor = kVariants[v].processor;
      spec.remove_plant_variation = e.remove_variation;
      spec.gains = in.tuned;
      spec.id = id(e.key, v);
      book.add(fly_report_flight(spec, in.scenarios));
      if (e.healthy_twin) {
        spec.id = id(e.key, v, "healthy");
        spec.remove_faults = true;
        book.add(fly_report_flight(spec, in.scenarios));
      }
    }
  }
  FlightSpec before;
  before.id = "yaw_nominal/hand_picked";
  before.scenario = "paper_mass_plus30";
  before.remove_plant_variation = true;
  before.gains = in.initial;
  book.add(fly_report_flight(before, in.scenarios));

  ReportContent out;
  out.figures.push_back(figure6(book, in, out.claims));
  out.figures.push_back(figure7(book, in, out.claims));
  out.figures.push_back(figure8(book, in, out.claims));
  out.figures.push_back(figure9(book, in, out.claims));
  out.figures.push_back(figure10(book, in, out.claims));
  out.figures.push_back(figure11(book, in, out.claims));
  out.figures.push_back(figure12(book, in, out.claims));
  out.figures.push_back(figure13(book, in, out.claims));
  out.claims.push_back(overall_claim(book));
  out.definitions_markdown = definitions();

  std::vector<std::vector<std::string>> rows;
  for (const Flight& f : book.all()) {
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
  std::string saturated;
  int saturated_count = 0;
  for (const Flight& f : book.all()) {
    if (f.metrics.saturation_fraction > 0.1) {
      ++saturated_count;
      saturated += (saturated.empty() ? "" : ", ") + std::string("`") + f.spec.id + "` " +
                   pct(100 * f.metrics.saturation_fraction);
    }
  }
  if (saturated_count > 0) {
    out.warnings_markdown =
        "- **Rotors saturated in more than 10 % of the control periods in " + std::to_string(saturated_count) + " of " +
        std::to_string(book.all().size()) + " flights** (" + saturated +
        "). Where this happens the controller chatters between the rotor limits on measurement noise (Fig. 13 "
        "shows U1 and U3); the tuning cost (ITAE of the tracking error only) neither sees nor penalises it. Numbers "
        "from those flights describe a bang-bang controller, not the linear LADRC of the paper.\n";
  }
  out.flights_markdown =
      markdown_table({"flight", "diverged", "IAE per tracked channel", "effort [s]", "saturated periods"}, rows);
  out.flights = std::move(book.all());
  return out;
}

}  // namespace ladrc::report

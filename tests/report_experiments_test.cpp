// The report as build_report assembles it from the experiment table and the figure files:
// one section per figure in the paper's order, every panel inside its figure's grid, claims
// from every figure, and the thresholds the definitions state are the table's.

#include "report/report_experiments.hpp"

#include <gtest/gtest.h>

#include "report/report_experiment_table.hpp"

namespace {

using namespace ladrc::report;

ReportContent shipped_report() {
  ReportInputs in;
  in.tuned = &ladrc::config::hand_picked_gains();
  in.initial = &ladrc::config::hand_picked_gains();
  in.gains_argument = "configs/gains/hand_picked.json";
  return build_report(in);
}

TEST(ReportExperiments, OneSectionPerFigureInThePapersOrderWithEveryPanelInsideItsGrid) {
  const ReportContent report = shipped_report();
  const char* stems[] = {"fig06_yaw_optimisation", "fig07_attitude_steps",       "fig08_hover_noise",
                         "fig09_disturbance",      "fig10_parameter_robustness", "fig11_rotor_fault",
                         "fig12_ellipse_fault",    "fig13_control_inputs"};
  ASSERT_EQ(report.figures.size(), std::size(stems));
  for (std::size_t i = 0; i < report.figures.size(); ++i) {
    const Figure& f = report.figures[i].figure;
    EXPECT_EQ(f.stem, stems[i]);
    EXPECT_FALSE(report.figures[i].heading.empty()) << f.stem;
    EXPECT_FALSE(report.figures[i].markdown.empty()) << f.stem;
    ASSERT_FALSE(f.panels.empty()) << f.stem;
    // The grid is stated beside the stem (report/report_experiments.cpp), the panels' cells in
    // the figure's own file: they must agree.
    for (const Panel& p : f.panels) {
      EXPECT_LT(p.row, f.rows) << f.stem << ": " << p.title;
      EXPECT_LE(p.column + p.column_span, f.columns) << f.stem << ": " << p.title;
    }
  }
  EXPECT_EQ(report.flights.size(), report_flights().size());
}

TEST(ReportExperiments, ClaimsComeFromEveryFigureThenTheOverallComparison) {
  const ReportContent report = shipped_report();
  ASSERT_EQ(report.claims.size(), 16u);
  std::vector<std::string> figures;
  for (const ClaimRow& c : report.claims) {
    if (figures.empty() || figures.back() != c.figure) figures.push_back(c.figure);
  }
  EXPECT_EQ(figures, (std::vector<std::string>{"Fig. 6", "Fig. 7", "Fig. 8", "Fig. 9", "Fig. 9(c)", "Fig. 10",
                                               "Fig. 11", "Fig. 12", "Fig. 13", "Sec. 4, 5"}));
}

TEST(ReportExperiments, DefinitionsAndRulesStateTheTablesThresholds) {
  const ReportContent report = shipped_report();
  for (const char* stated : {"overshoot within ±2 pp", "coupling below 5 % of the pulse", "max |Δψ| ≤ 2 % of the step",
                             "below 5 mm for good"}) {
    EXPECT_NE(report.definitions_markdown.find(stated), std::string::npos) << stated;
  }
  std::string rules;
  for (const ClaimRow& c : report.claims) rules += c.rule + "\n";
  for (const char* stated :
       {"within ±2 pp of the paper", "≤ 2 s after the onset; partly if ≤ 3 s", "≤ 0.07 rad; partly if ≤ 0.08",
        "≤ 30 % of the 3 rad/s² pulse", "partly if ≤ 50 %", "≤ 2 % of the 0.5 rad step; partly if ≤ 5 %",
        "at least 5 mm) from ≤ 8 s", "partly if ≤ 10 s", "(within 1 %)", "below 5 % of the 0.2 rad pulse"}) {
    EXPECT_NE(rules.find(stated), std::string::npos) << stated;
  }
}

// The report flies the airframe the gains were tuned for (gains.json "airframe"): its
// definitions must state the sample time the flights were sampled at, not the paper's.
TEST(ReportExperiments, DefinitionsStateTheSampleTimeOfTheAirframeFlown) {
  EXPECT_NE(shipped_report().definitions_markdown.find("(Ts = 0.01 s)"), std::string::npos);
  ladrc::plant::QuadrotorParams airframe;
  airframe.sample_time = 0.005;
  ladrc::config::GainsFile tuned = ladrc::config::hand_picked_gains();
  tuned.airframe = airframe;
  ReportInputs in;
  in.tuned = &tuned;
  in.initial = &ladrc::config::hand_picked_gains();
  in.gains_argument = "gains.json";
  in.scenarios = ScenarioSource("", airframe);
  const ReportContent report = build_report(in);
  EXPECT_NE(report.definitions_markdown.find("(Ts = 0.005 s)"), std::string::npos) << report.definitions_markdown;
  EXPECT_EQ(report.definitions_markdown.find("0.01 s"), std::string::npos) << report.definitions_markdown;
}

}  // namespace

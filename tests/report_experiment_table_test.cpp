// The report's experiment table as data: every flight has one id a reader can name, every
// experiment flies a shipped scenario whose numbers the table restates correctly, the
// variants fly the controllers the report says, and the verdict thresholds are the ones
// docs/reproduction.md documents.

#include "report/report_experiment_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>

#include "report/report_flight.hpp"

namespace {

using namespace ladrc::report;

TEST(ReportExperimentTable, ListsEveryFlightOnceUnderTheIdTheReportPrints) {
  const std::vector<FlightKey> keys = report_flights();
  // 8 experiments x 3 variants, 2 healthy twins x 3 variants, 1 before-tuning flight.
  ASSERT_EQ(keys.size(), 31u);
  std::set<std::string> ids;
  for (const FlightKey& k : keys) EXPECT_TRUE(ids.insert(flight_id(k)).second) << flight_id(k);
  // Ids are public: report tables and trace file names use them.
  EXPECT_EQ(flight_id(keys.front()), "attitude_steps/ladrc_tdc");
  EXPECT_EQ(flight_id({Experiment::kRotorFault, Variant::kPid, Twin::kHealthy}), "rotor_fault/pid/healthy");
  EXPECT_EQ(flight_id({Experiment::kEllipseFault, Variant::kLadrc}), "ellipse_fault/ladrc");
  EXPECT_EQ(flight_id(keys.back()), "yaw_nominal/hand_picked");
  // A healthy twin follows its flight directly.
  const auto faulty = std::find(keys.begin(), keys.end(), FlightKey{Experiment::kRotorFault, Variant::kPid});
  ASSERT_NE(faulty, keys.end());
  EXPECT_EQ(*(faulty + 1), (FlightKey{Experiment::kRotorFault, Variant::kPid, Twin::kHealthy}));
}

TEST(ReportExperimentTable, RowsFollowTheEnumAndNameShippedScenarios) {
  const ScenarioSource shipped("");
  int row = 0;
  for (const ExperimentSpec& e : experiment_table()) {
    EXPECT_EQ(static_cast<int>(e.experiment), row++) << e.key;
    EXPECT_EQ(&experiment_spec(e.experiment), &e) << e.key;
    EXPECT_NO_THROW(shipped.json(e.scenario)) << e.scenario;
  }
  EXPECT_EQ(row, 8);
}

// The figures measure from these numbers; a scenario file edited without the table would
// otherwise move the verdicts silently.
TEST(ReportExperimentTable, StepsOnsetsAndDisturbanceAreTheScenarioFilesNumbers) {
  const ScenarioSource shipped("");
  const ladrc::config::Json attitude = shipped.json(experiment_spec(Experiment::kAttitudeSteps).scenario);
  for (const char* axis : {"psi", "phi", "theta"}) {
    EXPECT_EQ(attitude["references"][axis]["rectangular"]["amplitude"].get<double>(),
              experiment_spec(Experiment::kAttitudeSteps).step)
        << axis;
  }
  for (Experiment e :
       {Experiment::kDisturbance, Experiment::kYawNominal, Experiment::kMassPlus30, Experiment::kInertiaMinus30}) {
    const ladrc::config::Json j = shipped.json(experiment_spec(e).scenario);
    EXPECT_EQ(j["references"]["psi"]["steps"][0]["value"].get<double>(), experiment_spec(e).step)
        << experiment_spec(e).key;
  }
  const ladrc::config::Json disturbance = shipped.json(experiment_spec(Experiment::kDisturbance).scenario);
  EXPECT_EQ(disturbance["disturbances"][0]["start"].get<double>(), experiment_spec(Experiment::kDisturbance).onset);
  EXPECT_EQ(disturbance["disturbances"][0]["amplitude"].get<double>(),
            experiment_spec(Experiment::kDisturbance).disturbance);
  for (Experiment e : {Experiment::kRotorFault, Experiment::kEllipseFault}) {
    const ladrc::config::Json j = shipped.json(experiment_spec(e).scenario);
    EXPECT_EQ(j["faults"][0]["start"].get<double>(), experiment_spec(e).onset) << experiment_spec(e).key;
    EXPECT_TRUE(experiment_spec(e).healthy_twin) << experiment_spec(e).key;
  }
}

TEST(ReportExperimentTable, VariantKeysRoundTripAndUnknownKeysAreRefused) {
  for (Variant v : kVariants) EXPECT_EQ(variant_from_key(variant_key(v)), v) << variant_key(v);
  EXPECT_EQ(variant_key(Variant::kLadrcTdc), "ladrc_tdc");
  EXPECT_EQ(variant_key(Variant::kLadrc), "ladrc");
  EXPECT_EQ(variant_key(Variant::kPid), "pid");
  EXPECT_EQ(variant_from_key("LADRC"), std::nullopt);
  EXPECT_EQ(variant_from_key(""), std::nullopt);
}

TEST(ReportExperimentTable, VariantsFlyTheControllersTheReportNames) {
  EXPECT_EQ(variant_spec(Variant::kLadrcTdc).controller, ReportController::kLadrc);
  EXPECT_TRUE(variant_spec(Variant::kLadrcTdc).fault_processor);
  EXPECT_EQ(variant_spec(Variant::kLadrc).controller, ReportController::kLadrc);
  EXPECT_FALSE(variant_spec(Variant::kLadrc).fault_processor);
  EXPECT_EQ(variant_spec(Variant::kPid).controller, ReportController::kPid);
  EXPECT_FALSE(variant_spec(Variant::kPid).fault_processor);
}

TEST(ReportExperimentTable, TwinsChangeOnlyWhatTheirNameSays) {
  ladrc::config::GainsFile tuned, initial;
  const FlightSpec faulty = flight_spec({Experiment::kRotorFault, Variant::kPid}, tuned, initial);
  const FlightSpec healthy = flight_spec({Experiment::kRotorFault, Variant::kPid, Twin::kHealthy}, tuned, initial);
  EXPECT_EQ(healthy.scenario, faulty.scenario);
  EXPECT_FALSE(faulty.remove_faults);
  EXPECT_TRUE(healthy.remove_faults);
  EXPECT_EQ(healthy.controller, ReportController::kPid);
  EXPECT_EQ(healthy.gains, &tuned);

  const FlightSpec after = flight_spec({Experiment::kYawNominal, Variant::kLadrc}, tuned, initial);
  const FlightSpec before =
      flight_spec({Experiment::kYawNominal, Variant::kLadrc, Twin::kInitialGains}, tuned, initial);
  EXPECT_EQ(after.gains, &tuned);
  EXPECT_EQ(before.gains, &initial);
  EXPECT_EQ(before.scenario, "paper_mass_plus30");
  EXPECT_TRUE(before.remove_plant_variation);  // yaw_nominal: the nominal plant
  EXPECT_FALSE(before.fault_processor);
  EXPECT_FALSE(before.remove_faults);
  EXPECT_EQ(before.id, "yaw_nominal/hand_picked");
}

// Changing a threshold changes verdicts: it must be a decision, made here and in
// docs/reproduction.md ("How the numbers are measured", and each claim's rule) together.
TEST(ReportExperimentTable, ThresholdsAreTheDocumentedOnes) {
  const Thresholds& t = kThresholds;
  // Fig. 7: overshoot within ±2 pp of the paper; coupling below 5 % of the pulse, counted once
  // a reference has held for 2 s.
  EXPECT_EQ(std::tuple(t.overshoot_tolerance_pp, t.coupling_fraction, t.quiet_time), std::tuple(2.0, 0.05, 2.0));
  // Fig. 9: the noise band at least 2 % of the step; the paper's 2 s (partly 3 s) and 0.07 rad
  // (partly 0.08); the ESO within 30 % of the pulse (partly 50 %).
  EXPECT_EQ(std::tuple(t.noise_band_floor, t.recovery_bound, t.recovery_slack), std::tuple(0.02, 2.0, 1.0));
  EXPECT_EQ(std::tuple(t.peak_bound, t.peak_slack, t.eso_fraction, t.eso_slack_fraction),
            std::tuple(0.07, 0.01, 0.3, 0.2));
  // Fig. 10: curves coincide within 2 % of the step (partly 5 %).
  EXPECT_EQ(std::pair(t.coincide_fraction, t.coincide_partly_fraction), std::pair(0.02, 0.05));
  // Fig. 11, 12: the fault's effect gone below 5 mm; the paper's 8 s (partly 10 s); with the
  // TDC the tracking no worse than 1 % above without.
  EXPECT_EQ(std::tuple(t.fault_threshold, t.fault_recovery_bound, t.fault_recovery_slack, t.tracking_ratio),
            std::tuple(0.005, 8.0, 2.0, 1.01));
  // "Read this first": rotors saturated in more than 10 % of the periods.
  EXPECT_EQ(t.saturation_warning, 0.1);
}

}  // namespace

#pragma once
// The paper's section-4 experiments as `ladrc-tune report` flies them, as data: the three
// controller variants, the eight experiments (a scenario file, how it is edited, which twins
// fly beside it, the step and event its figures measure from), the flights that makes, and
// the thresholds of every verdict. Figures (report/report_fig*.cpp) name a flight by its
// FlightKey, so that a flight nobody flies is a logic_error naming it, never a misspelt id;
// the id strings ("rotor_fault/pid/healthy") exist only for readers (report tables, trace
// file names). Layout and prose are not here: report/report_figure_kit.hpp, the figure files.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "config/gains_file.hpp"
#include "report/report_flight.hpp"

namespace ladrc::report {

// The controllers every experiment compares, in the table's order (the paper's controller
// first). Ids and files use the keys, never the numbers.
enum class Variant { kLadrcTdc, kLadrc, kPid };
inline constexpr std::array<Variant, 3> kVariants = {Variant::kLadrcTdc, Variant::kLadrc, Variant::kPid};

struct VariantSpec {
  const char* key;  // in flight ids: "ladrc_tdc"
  ReportController controller;
  bool fault_processor;  // the TDC fault processor between the cascade and the mixer
};
const VariantSpec& variant_spec(Variant v);
std::string_view variant_key(Variant v);
std::optional<Variant> variant_from_key(std::string_view key);  // nullopt for an unknown key

// One value per variant, indexed by the variant (a measurement per controller).
template <typename T>
class PerVariant {
 public:
  T& operator[](Variant v) { return values_[static_cast<std::size_t>(v)]; }
  const T& operator[](Variant v) const { return values_[static_cast<std::size_t>(v)]; }

 private:
  std::array<T, kVariants.size()> values_{};
};

enum class Experiment {
  kAttitudeSteps,
  kHoverNoise,
  kDisturbance,
  kYawNominal,
  kMassPlus30,
  kInertiaMinus30,
  kRotorFault,
  kEllipseFault
};

// One experiment: every variant flies the scenario; the twins fly it again with one thing
// changed. `step`, `onset` and `disturbance` restate the scenario file's numbers that the
// figures measure from (tests/report_experiment_table_test.cpp holds them to the files).
struct ExperimentSpec {
  Experiment experiment;
  const char* key;              // in flight ids: "attitude_steps"
  const char* scenario;         // configs/scenarios/<scenario>.json
  bool remove_plant_variation;  // flown without the file's "plant_variation": the nominal plant
  bool healthy_twin;            // each variant also flown without the file's "faults" (same noise)
  bool initial_gains_twin;      // plain LADRC also flown with the initial gains (Fig. 6's "before")
  double step;                  // the reference step or pulse relative thresholds refer to [rad]; 0: none
  double onset;                 // when the disturbance or the fault starts [s]; 0: none
  double disturbance;           // the disturbance pulse's amplitude [rad/s²]; 0: none
};
// The experiments in the order they are flown and listed.
std::span<const ExperimentSpec> experiment_table();
const ExperimentSpec& experiment_spec(Experiment e);

// Which flight of an experiment and variant: as filed, or a twin.
enum class Twin {
  kAsFiled,
  kHealthy,       // the file's "faults" removed: the same flight, noise included, without the fault
  kInitialGains,  // flown with the initial gains instead of the gains under test (plain LADRC only)
};

struct FlightKey {
  Experiment experiment;
  Variant variant;
  Twin twin = Twin::kAsFiled;
  bool operator==(const FlightKey&) const = default;
};

// What readers see: "attitude_steps/ladrc_tdc", "rotor_fault/pid/healthy",
// "yaw_nominal/hand_picked" (the initial-gains twin, plain LADRC by definition).
std::string flight_id(const FlightKey& key);
// Every flight of the report, in the order the report lists them: per experiment, per
// variant, the flight then its healthy twin; the initial-gains twins last.
std::vector<FlightKey> report_flights();
// How to fly `key`: its scenario and edits, its controller, and `tuned` or `initial` gains.
FlightSpec flight_spec(const FlightKey& key, const config::GainsFile& tuned, const config::GainsFile& initial);

// Every number a verdict compares with, stated once: the claims' rules and the report's
// definitions are written from these. Fractions are of the experiment's `step` (or pulse).
struct Thresholds {
  double overshoot_tolerance_pp = 2.0;     // Fig. 7: reproduced within ± this of the paper [pp]
  double coupling_fraction = 0.05;         // Fig. 7: "almost no effect": worst off-axis error
  double quiet_time = 2.0;                 // Fig. 7: [s] a reference holds before its error counts as coupling
  double noise_band_floor = 0.02;          // Fig. 9: the pre-disturbance noise band is at least this
  double recovery_bound = 2.0;             // Fig. 9: the paper's "stable within 2 s" [s after the onset]
  double recovery_slack = 1.0;             //   partly when this much later [s]
  double peak_bound = 0.07;                // Fig. 9: the paper's "error below 0.07 rad" [rad]
  double peak_slack = 0.01;                //   partly when this much above [rad]
  double eso_fraction = 0.3;               // Fig. 9(c): RMS(z3 - f_true) at most this fraction of the pulse
  double eso_slack_fraction = 0.2;         //   partly when this fraction more
  double coincide_fraction = 0.02;         // Fig. 10: "curves coincide": max |Δψ|
  double coincide_partly_fraction = 0.05;  //   partly up to this
  double fault_threshold = 0.005;          // Fig. 11, 12: a fault-induced deviation is gone below this [m]
  double fault_recovery_bound = 8.0;       // Fig. 11: the paper's "stable within 8 s" [s after the fault]
  double fault_recovery_slack = 2.0;       //   partly when this much later [s]
  double tracking_ratio = 1.01;            // Fig. 12: with TDC the tracking error at most this times without
  double saturation_warning = 0.1;         // "Read this first": rotors saturated in more than this fraction
};
inline constexpr Thresholds kThresholds{};

}  // namespace ladrc::report

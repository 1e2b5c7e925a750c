#include "report/report_experiment_table.hpp"

#include <stdexcept>

namespace ladrc::report {
namespace {

// Indexed by Variant.
constexpr VariantSpec kVariantSpecs[] = {
    {"ladrc_tdc", ReportController::kLadrc, true},
    {"ladrc", ReportController::kLadrc, false},
    {"pid", ReportController::kPid, false},
};

// Indexed by Experiment. yaw_nominal is paper_mass_plus30 without its plant variation: the
// nominal curve of Fig. 10, and the yaw step of Fig. 6.
constexpr ExperimentSpec kExperiments[] = {
    // experiment, key, scenario, nominal plant, healthy twin, initial-gains twin, step, onset, disturbance
    {Experiment::kAttitudeSteps, "attitude_steps", "paper_attitude_steps", false, false, false, 0.2, 0.0, 0.0},
    {Experiment::kHoverNoise, "hover_noise", "paper_hover_noise", false, false, false, 0.0, 0.0, 0.0},
    {Experiment::kDisturbance, "disturbance", "paper_disturbance", false, false, false, 0.5, 8.0, 3.0},
    {Experiment::kYawNominal, "yaw_nominal", "paper_mass_plus30", true, false, true, 0.5, 0.0, 0.0},
    {Experiment::kMassPlus30, "mass_plus30", "paper_mass_plus30", false, false, false, 0.5, 0.0, 0.0},
    {Experiment::kInertiaMinus30, "inertia_minus30", "paper_inertia_minus30", false, false, false, 0.5, 0.0, 0.0},
    {Experiment::kRotorFault, "rotor_fault", "paper_rotor_fault", false, true, false, 0.0, 20.0, 0.0},
    {Experiment::kEllipseFault, "ellipse_fault", "paper_ellipse_fault", false, true, false, 0.0, 20.0, 0.0},
};

// The tables are indexed by the enums: a reordered row is a bug found before any flight.
constexpr bool rows_in_enum_order() {
  for (std::size_t i = 0; i < std::size(kExperiments); ++i) {
    if (static_cast<std::size_t>(kExperiments[i].experiment) != i) return false;
  }
  return true;
}
static_assert(rows_in_enum_order(), "kExperiments rows must follow the order of enum Experiment");
static_assert(std::size(kVariantSpecs) == kVariants.size());

}  // namespace

const VariantSpec& variant_spec(Variant v) { return kVariantSpecs[static_cast<std::size_t>(v)]; }

std::string_view variant_key(Variant v) { return variant_spec(v).key; }

std::optional<Variant> variant_from_key(std::string_view key) {
  for (Variant v : kVariants) {
    if (variant_key(v) == key) return v;
  }
  return std::nullopt;
}

std::span<const ExperimentSpec> experiment_table() { return kExperiments; }

const ExperimentSpec& experiment_spec(Experiment e) { return kExperiments[static_cast<std::size_t>(e)]; }

std::string flight_id(const FlightKey& key) {
  const std::string experiment = experiment_spec(key.experiment).key;
  switch (key.twin) {
    case Twin::kAsFiled:
      return experiment + "/" + variant_spec(key.variant).key;
    case Twin::kHealthy:
      return experiment + "/" + variant_spec(key.variant).key + "/healthy";
    case Twin::kInitialGains:
      return experiment + "/hand_picked";
  }
  throw std::logic_error("flight_id: unknown twin");
}

std::vector<FlightKey> report_flights() {
  std::vector<FlightKey> keys;
  for (const ExperimentSpec& e : kExperiments) {
    for (Variant v : kVariants) {
      keys.push_back({e.experiment, v});
      if (e.healthy_twin) keys.push_back({e.experiment, v, Twin::kHealthy});
    }
  }
  for (const ExperimentSpec& e : kExperiments) {
    if (e.initial_gains_twin) keys.push_back({e.experiment, Variant::kLadrc, Twin::kInitialGains});
  }
  return keys;
}

FlightSpec flight_spec(const FlightKey& key, const config::GainsFile& tuned, const config::GainsFile& initial) {
  const ExperimentSpec& e = experiment_spec(key.experiment);
  const VariantSpec& v = variant_spec(key.variant);
  FlightSpec spec;
  spec.id = flight_id(key);
  spec.scenario = e.scenario;
  spec.controller = v.controller;
  spec.fault_processor = v.fault_processor;
  spec.remove_faults = key.twin == Twin::kHealthy;
  spec.remove_plant_variation = e.remove_plant_variation;
  spec.gains = key.twin == Twin::kInitialGains ? &initial : &tuned;
  return spec;
}

}  // namespace ladrc::report

#pragma once
// Validation of a stage's gains on flights the optimiser never saw (docs/jobs.md,
// "Validation"): every noisy scenario entry of the stage flown with the job's validation
// noise seeds (config::ValidationSpec, disjoint from every training seed) crossed with the
// entry's other variants (mass, inertia, rotor faults). An entry without noise has no unseen
// flight to offer: it is validated on its training flights, and says so (unseen == false).
//
//   entry e, gains g:  J_e,k(g) = rollout cost of validation flight k of e   (k = 1..n_e)
//                      mean, p90 (nearest rank: the ceil(0.9 n_e)-th smallest), worst
//   stage, gains g:    the stage's ensemble aggregate of the entry means, each entry weighted
//                      by its weight times its training flights (as it weighs in training)
//
// The flights decide nothing: they never enter an optimiser, the evaluation log, a
// checkpoint or the no-regression guard. Each is a pure function of (gains, prepared
// flight), flown in parallel on this process with one slot per (gain set, flight), so the
// numbers are the same on any thread or rank count and after a resume. A flight is prepared
// (its references and noise realised) only while it is flown: held prepared, 1000 seeds of a
// four-stage job would keep about a gigabyte from the first stage to the outputs.
// tests/stage_validation_test.cpp.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "config/job.hpp"
#include "objectives/controller_setup.hpp"
#include "simulation/prepared_scenario.hpp"

namespace ladrc::tuning {

struct ValidationStats {
  double mean = 0.0;
  double p90 = 0.0;    // nearest rank
  double worst = 0.0;  // largest
  double best = 0.0;   // smallest: worst / best is the spread one draw of noise makes
};

// Mean, nearest-rank 90th percentile, largest and smallest of `costs` (not empty).
ValidationStats validation_stats(std::span<const double> costs);

// One entry of a stage's "scenarios" list and its validation flights.
struct ValidationEntry {
  std::string scenario;               // the entry's scenario name ("#entry=K" added when two entries share it)
  double weight = 1.0;                // entry weight x training flights: its weight in the stage cost
  bool unseen = true;                 // false: no noise, the validation flights are its training flights
  std::vector<std::size_t> training;  // its flights in the stage's list (StageSpec::scenarios)
  std::size_t first = 0, count = 0;   // its validation flights, [first, first + count) of flights()
};

class StageValidation {
 public:
  // Lists the validation flights of `stage` for the job's validation seeds (not empty). Each
  // is one of the stage's training flights with another noise seed, which prepares as the
  // training flight did (the seed only keys the noise stream), so it is not checked again.
  StageValidation(const config::Job& job, const config::StageSpec& stage, int threads);

  const std::vector<ValidationEntry>& entries() const { return entries_; }
  std::size_t flight_count() const { return flights_.size(); }

  // The cost of every validation flight with each gain set: out[g * flight_count() + f],
  // flown in parallel.
  std::vector<double> fly(std::span<const objectives::LadrcGainSet> gains) const;
  // Per entry, the statistics of one gain set's flight costs (flight_count() of them).
  std::vector<ValidationStats> entry_stats(std::span<const double> flight_costs) const;
  // The stage's validated cost from entry_stats(): its ensemble aggregate of the means.
  double stage_cost(std::span<const ValidationStats> stats) const;

 private:
  std::vector<ValidationEntry> entries_;
  // What prepare_scenario() needs of each validation flight.
  struct Flight {
    simulation::Scenario scenario;
    plant::QuadrotorParams plant;
  };
  std::vector<Flight> flights_;
  objectives::CostSpec cost_;
  objectives::EnsembleSpec ensemble_;
  control::EsoDiscretisation eso_;
  int threads_;
};

// What metrics.json's "validation" holds (tune_outputs.hpp), per stage and scenario entry.
struct ScenarioValidation {
  std::string scenario;
  double weight = 1.0;
  bool unseen = true;
  std::size_t flights = 0;
  double train_cost = 0.0;  // the final gains, mean over the entry's training flights
  ValidationStats final, job_initial, stage_tuned;
  bool worse_than_job_initial() const { return final.mean > job_initial.mean; }
};

struct StageValidationOutcome {
  std::string stage;
  double train_cost = 0.0;  // the final gains' stage cost on the training flights (cost_final)
  double final = 0.0, job_initial = 0.0, stage_tuned = 0.0;  // stage_cost() of each gain set
  std::vector<ScenarioValidation> scenarios;
};

struct ValidationOutcome {
  std::vector<std::uint64_t> seeds;  // empty: off
  std::string off_reason;            // why it is off
  std::vector<StageValidationOutcome> stages;
  bool enabled() const { return !seeds.empty(); }
  // Entries validated on their training flights only (no noise), "stage/scenario".
  std::vector<std::string> seen_only() const;
};

}  // namespace ladrc::tuning

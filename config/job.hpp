#pragma once
// A tuning job (docs/jobs.md): the nominal plant, the gains to start from, and an ordered
// list of stages, each tuning some loops jointly on its scenarios with its cost, ensemble
// aggregation and optimiser. Stages run in order; each feeds its tuned gains to the next.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/job_files.hpp"
#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "objectives/controller_setup.hpp"
#include "objectives/cost.hpp"
#include "objectives/ensemble.hpp"
#include "objectives/stage_objective.hpp"
#include "optimizer/bounds_scaling.hpp"
#include "optimizer/optimizer_registry.hpp"
#include "plant/quadrotor_params.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::config {

struct ParameterBox {
  double lower = 0.0;
  double upper = 0.0;
  optimizer::Scaling scaling = optimizer::Scaling::kLog;
};

struct StageScenarioSpec {
  std::string name;  // after variant expansion, e.g. "paper_hover_noise#seed=2"
  simulation::Scenario scenario;
  plant::QuadrotorParams plant;  // nominal model the scenario is flown with
  double weight = 1.0;
  // Position of the stage's "scenarios" entry this flight came from: the variants of one
  // entry share it, and validation (tuning/stage_validation.hpp) groups flights by it.
  std::size_t entry = 0;
};

struct StageSpec {
  std::string name;
  std::vector<control::Loop> loops;
  // Box per tuned loop and gain (b0, w0, wc), indexed by loop_index.
  std::array<std::array<ParameterBox, 3>, control::kLoopCount> boxes{};
  std::vector<StageScenarioSpec> scenarios;
  objectives::CostSpec cost;
  objectives::EnsembleSpec ensemble;
  objectives::StageConstraints constraints;
  optimizer::OptimizerOptions optimizer;
  // Overrides every scenario's own "fault_processor" when the job or the stage sets one.
  std::optional<simulation::FaultProcessorSpec> fault_processor;
};

// Validation flights (docs/jobs.md, "Validation"): every noisy scenario flown with fresh
// noise seeds after each stage and at the end. They decide nothing.
struct ValidationSpec {
  // Disjoint from every noise seed of every flight of the job's stages, no repeats; empty
  // switches validation off.
  std::vector<std::uint64_t> noise_seeds;
  std::string off_reason;  // why noise_seeds is empty, for metrics.json
};

// A scenario of the job that flies other plant keys than the job's airframe (validate says
// so; docs/jobs.md, "Plant"): one per stage scenarios entry.
struct PlantOverride {
  std::string at;                 // the entry's pointer, "/stages/0/scenarios/1"
  std::string scenario;           // its scenario's name
  std::vector<std::string> keys;  // in config/plant_keys.hpp order
  std::string changes;            // "substeps 1 -> 4": the job's value, then the scenario's
};

struct Job {
  std::string name = "job";
  std::string description;
  std::string source;  // file path or "built-in configs/paper.json"
  std::string text;    // the job as read, so a checkpoint can resume it unchanged
  // The job's airframe of record: every flight starts from it, the gains are tuned for it and
  // gains.json's "airframe" records it (its sample time is every flight's).
  plant::QuadrotorParams plant;
  std::string airframe_source;  // the airframe file it was read from (as InputFile::path), or empty
  std::vector<PlantOverride> plant_overrides;
  control::EsoDiscretisation eso = control::EsoDiscretisation::kZeroOrderHold;
  objectives::LadrcGainSet initial_gains{};  // what every loop starts from
  std::string initial_gains_source;
  std::uint64_t seed = 1;
  int threads = 0;           // 0: every core OpenMP reports
  int checkpoint_every = 5;  // optimiser batches between checkpoints
  // Weight of the penalty on any flight of the job ending worse than with the initial gains
  // (objectives/regression_guard.hpp); 0 switches the guard off.
  double no_regression_weight = 1000.0;
  std::string header_namespace = "tuned_gains";  // C++ namespace of gains.hpp
  std::vector<StageSpec> stages;
  ValidationSpec validation;
  // Every file the job was read from, in reading order, a file once per reading: the job file
  // (when read from one), the airframe file, the initial gains file and each scenario file. A
  // checkpoint records them so that a resume refuses inputs that changed (tuning/checkpoint.hpp).
  std::vector<InputFile> inputs;
};

// Default box of each loop's gains: b0 within a factor 10 of its nominal value, bandwidths
// over the range a loop of that kind can use at Ts = 0.01 s (docs/jobs.md).
std::array<ParameterBox, 3> default_box(control::Loop loop, const plant::QuadrotorParams& nominal);

}  // namespace ladrc::config

#pragma once
// By-name dispatch: one options struct for every optimiser, so that a job file or the CLI
// can pick `pso`, `hpso`, `sd` or `nlopt:<NAME>[+<LOCAL>]` with a string.

#include <cstdint>
#include <string>
#include <vector>

#include "optimizer/hpso.hpp"
#include "optimizer/nlopt_adapter.hpp"
#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/pso.hpp"
#include "optimizer/steepest_descent.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

struct OptimizerOptions {
  // Field names are the keys of a job's "optimizer" object (docs/jobs.md): "name" there is
  // this name, and a validation issue's field after its section prefix is the key to report.
  //
  // "pso", "hpso" (the paper's hybrid, the default), "sd" (multi-start steepest descent)
  // or "nlopt:<NAME>[+<LOCAL>]"; for NLopt the name sets nlopt.algorithm/local_algorithm.
  std::string name = "hpso";
  // Every random stream is keyed by this seed; same seed => same result on any thread count.
  std::uint64_t seed = 0;
  StoppingCriteria stop;
  PsoOptions pso;             // pso, and the swarm of hpso
  SteepestDescentOptions sd;  // sd (multi-start steepest descent)
  NloptOptions nlopt;         // nlopt:* (tolerances, population, block size)
  HpsoRefinement hpso;        // hpso's refinements (its swarm is `pso`)

  HpsoOptions hpso_options() const { return HpsoOptions{pso, hpso}; }

  // Every issue, with fields prefixed "stop.", "pso.", "sd.", "hpso.", "nlopt." ("name" for
  // the name). Only the sections the chosen optimiser uses are checked.
  OptionIssues validate() const;
};

// The names accepted by OptimizerOptions::name, NLopt ones spelled out in full
// ("nlopt:GN_CRS2_LM", ...).
std::vector<std::string> optimizer_names();

// Runs the chosen optimiser. Throws std::invalid_argument listing every issue if the
// options are invalid; rethrows whatever the objective throws.
Summary minimize(const Problem& problem, const OptimizerOptions& options);

}  // namespace ladrc::optimizer

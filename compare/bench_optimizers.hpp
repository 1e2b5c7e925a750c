#pragma once
// The optimisers `compare` and `optimize` accept: the core library's (pso, hpso, sd,
// nlopt:*) plus, in a build that found pagmo2, its peers pagmo:pso, pagmo:pso_gen,
// pagmo:cmaes, pagmo:sade and pagmo:de1220 (optimizer/pagmo/pagmo_adapter.hpp).
//
// pagmo2 is a benchmark peer only (DESIGN.md), so the tuner and job files keep using
// optimizer::minimize and never see a pagmo: name.

#include <string>
#include <vector>

#include "optimizer/optimizer_registry.hpp"

namespace ladrc::compare {

// True if this build has the pagmo2 peers.
bool have_pagmo();
// Every name accepted by validate/minimize_bench_optimizer.
std::vector<std::string> bench_optimizer_names();
// Every issue of `options` for its optimiser, fields named as OptimizerOptions::validate
// does (a pagmo population issue is reported as pso.swarm_size, which sets it). A pagmo:
// name in a build without pagmo2, or whose module cannot be loaded (it is loaded here, once:
// optimizer/pagmo/pagmo_module.hpp), is an issue on "name" saying so.
optimizer::OptionIssues validate_bench_optimizer(const optimizer::OptimizerOptions& options);
// Runs it; throws std::invalid_argument listing every issue if the options are invalid.
optimizer::Summary minimize_bench_optimizer(const optimizer::Problem& problem,
                                            const optimizer::OptimizerOptions& options);

}  // namespace ladrc::compare

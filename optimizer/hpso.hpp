#pragma once
// Hybrid PSO of the paper (section 3.2, steps 1-5): a global-best PSO (pso.hpp) whose
// global best, after every iteration in which the swarm improved it (the paper's "P_g
// updated" flag), is refined by steepest descent (steepest_descent.hpp) before the next
// velocity update. The refined point replaces the global best only if its cost is lower;
// personal bests are left alone, so the swarm keeps its diversity.
//
// Defaults are Table 2: swarm 100, 100 iterations (StoppingCriteria), c1 = c2 = 2, initial
// step l = 1.0 in normalised coordinates. Every descent evaluation (gradient batches and
// line-search points) counts against the same budget as the swarm.

#include <cstdint>

#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/pso.hpp"
#include "optimizer/steepest_descent.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

struct HpsoOptions {
  PsoOptions swarm;                  // Table 2 defaults
  SteepestDescentOptions descent;    // initial_step = Table 2's l = 1.0

  OptionIssues validate() const {
    OptionIssues issues;
    append_prefixed(issues, swarm.validate(), "pso");
    append_prefixed(issues, descent.validate(), "sd");
    return issues;
  }
};

// Throws std::invalid_argument listing every issue if options or stop are invalid.
Summary minimize_hpso(const Problem& problem, const HpsoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed);

}  // namespace ladrc::optimizer

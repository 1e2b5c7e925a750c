#pragma once
// Hybrid PSO of the paper (section 3.2, steps 1-5): a global-best PSO (pso.hpp) whose
// global best, after every iteration in which the swarm improved it (the paper's "P_g
// updated" flag), is refined by steepest descent (steepest_descent.hpp) before the next
// velocity update. The refined point replaces the global best only if its cost is lower;
// personal bests are left alone, so the swarm keeps its diversity. A refinement that
// improved the global best counts as an update too (HpsoOptions::resume_descent).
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
  // The paper refines P_g whenever it "has been updated"; a descent that improved P_g and
  // stopped only on its iteration limit has updated it too, so the next iteration resumes
  // from there. Without this, a long valley (Rosenbrock) is walked only
  // descent.max_iterations steps per swarm improvement, and the swarm seldom beats the
  // refined point again. false = refine only after the swarm itself improved P_g.
  bool resume_descent = true;
  // Budget share of the refinements: a refinement starts only while the descents have used
  // at most this fraction of the evaluations spent so far, so the swarm keeps the rest
  // whatever the landscape does to the descents. 1 = no limit (the paper's rule alone).
  double descent_share = 1.0;
  // Start each refinement's line search from the step that the previous refinement last
  // accepted (one growth factor longer) instead of from initial_step: the global best moves
  // little between refinements, so the step that fitted there fits again, and the halvings
  // from l = 1.0 down to it are saved. The very first refinement starts from l.
  bool carry_step = false;
  // Ring topologies only (pso.hpp): hand the refined global best to the swarm as the
  // personal best of the particle that found it. Off, the swarm explores on its own and the
  // descents refine the best point found so far on the side, so a descent into one basin
  // does not pull the neighbours there too.
  bool share_refined = true;

  OptionIssues validate() const {
    OptionIssues issues;
    append_prefixed(issues, swarm.validate(), "pso");
    append_prefixed(issues, descent.validate(), "sd");
    if (!(descent_share > 0.0 && descent_share <= 1.0)) {
      issues.push_back({"hpso.descent_share", issue_value(descent_share), "must be in (0, 1]"});
    }
    return issues;
  }
};

// Throws std::invalid_argument listing every issue if options or stop are invalid.
Summary minimize_hpso(const Problem& problem, const HpsoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed);

}  // namespace ladrc::optimizer

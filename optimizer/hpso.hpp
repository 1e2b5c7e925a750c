#pragma once
// Hybrid PSO of the paper (section 3.2, steps 1-5): a particle swarm (pso.hpp) whose global
// best P_g, after every iteration in which the swarm improved it (the paper's "P_g updated"
// flag), is refined by steepest descent (steepest_descent.hpp) before the next velocity
// update. The refined point replaces P_g only if its cost is lower. With a ring topology it
// also becomes the personal best of the particle that found P_g, so that its neighbours are
// pulled to it; other personal bests are left alone, so the swarm keeps its diversity.
//
// Table 2: swarm 100, 100 iterations (StoppingCriteria), c1 = c2 = 2, initial step
// l = 1.0 in normalised coordinates. Every descent evaluation (gradient batches and
// line-search points) counts against the same budget as the swarm.
//
// Departures from a literal reading, each measured on the x-vx-theta stage of
// configs/paper.json (docs/optimizer.md, docs/benchmarks.md): the swarm's social term is a
// ring that grows into the global best (PsoOptions), the refinement is a short, cheap
// descent (hpso_descent_defaults) and the descents together get at most descent_share of
// the evaluations.

#include <cstdint>

#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/pso.hpp"
#include "optimizer/steepest_descent.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

// The refinement HPSO runs by default, cheaper than the `sd` optimiser's descent to
// convergence: forward differences (d points instead of 2d), 3 iterations per refinement,
// and up to 4 step doublings when the first trial step is accepted. On the tuning costs a
// gradient carries only a short way (rotor-saturation penalties make them piecewise
// constant on a fine scale), so many short refinements beat a few long ones.
inline SteepestDescentOptions hpso_descent_defaults() {
  SteepestDescentOptions d;
  d.gradient = GradientScheme::kForward;
  d.descent_iterations = 3;
  d.descent_expansions = 4;
  return d;
}

// What HPSO adds to the swarm: the refinements of P_g.
struct HpsoRefinement {
  SteepestDescentOptions descent = hpso_descent_defaults();  // initial_step = Table 2's l = 1.0
  // The paper refines P_g whenever it "has been updated"; true counts an update by the
  // descent itself: a descent that improved P_g and stopped on its iteration limit resumes
  // at the next iteration (walks a long valley such as Rosenbrock's further). Off by
  // default: with short descents on a rugged cost, each resumed descent mostly drags the
  // swarm's best deeper into the basin it happens to be in.
  bool resume_descent = false;
  // Budget share of the refinements: a refinement starts only while the descents have used
  // less than this fraction of the evaluations spent so far, and stops at it, so the swarm
  // keeps the rest whatever the landscape does to the descents. 1 = no limit (the paper's
  // rule alone).
  double descent_share = 0.1;
  // Start each refinement's line search from the step that the previous refinement last
  // accepted (one growth factor longer) instead of from initial_step: P_g moves little
  // between refinements, so the step that fitted there fits again, and the halvings from
  // l = 1.0 down to it are saved. The first refinement starts from l.
  bool carry_step = true;

  OptionIssues validate() const {
    OptionIssues issues;
    append_prefixed(issues, descent.validate(), "sd");
    if (!(descent_share > 0.0 && descent_share <= 1.0)) {
      issues.push_back({"hpso.descent_share", issue_value(descent_share), "must be in (0, 1]"});
    }
    return issues;
  }
};

struct HpsoOptions {
  PsoOptions swarm;  // Table 2 defaults
  HpsoRefinement refinement;

  OptionIssues validate() const {
    OptionIssues issues;
    append_prefixed(issues, swarm.validate(), "pso");
    const OptionIssues own = refinement.validate();
    issues.insert(issues.end(), own.begin(), own.end());
    return issues;
  }
};

// Throws std::invalid_argument listing every issue if options or stop are invalid.
Summary minimize_hpso(const Problem& problem, const HpsoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed);

}  // namespace ladrc::optimizer

#pragma once
// Particle swarm optimisation in normalised coordinates (the `pso` optimiser, and the swarm
// half of `hpso`).
//
// Iteration 0 places swarm_size particles uniformly in [0,1]^d with velocities uniform in
// [-velocity_clamp, velocity_clamp] and evaluates them as one batch. Each later iteration
// updates every particle i, per dimension, with r1, r2 ~ U[0,1) drawn from the stream keyed
// (seed, iteration, i):
//   linear inertia:  v <- w v + c1 r1 (p_i - x) + c2 r2 (g_i - x)
//   constriction:    v <- chi (v + c1 r1 (p_i - x) + c2 r2 (g_i - x)),
//                    chi = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = c1 + c2 > 4 (Clerc)
// clamps |v| <= velocity_clamp, moves x <- x + v, applies bound handling, and evaluates the
// whole swarm as one batch (truncated if the budget runs out), then updates personal bests
// p_i and the global best g. The social attractor g_i is g itself (global topology) or the
// best personal best among particle i and its ring neighbours (i - r .. i + r in index
// order). The update is synchronous (every particle sees the bests of the previous
// iteration), which is what makes the batch, and the thread count, irrelevant to the
// result.
//
// Default topology: a ring of radius 2 for the first 30 % of the run, growing linearly to
// the whole swarm (the global best) at the end. A global best from the start makes the
// whole swarm follow the first good point: the x stage of configs/paper.json has two basins
// about 2 % apart, and with the global best hpso ended in the better one for 1 seed of 5,
// with the growing ring for 3 of 5 (docs/optimizer.md); the growth to the global best then
// converges in it.
//
// The inertia weight w falls linearly from inertia_start to inertia_end with the run's
// progress (the larger of the iteration and evaluation fractions used, so it ends on time
// whichever limit binds): exploration first, convergence last (Shi & Eberhart 1998).

#include <cstddef>
#include <cstdint>
#include <functional>

#include <Eigen/Core>

#include "optimizer/counted_objective.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/option_issue.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/stopping.hpp"
#include "optimizer/summary.hpp"

namespace ladrc::optimizer {

struct PsoOptions {
  // Table 2: particle swarm size 100.
  std::size_t swarm_size = 100;
  // Table 2: acceleration factors c1 = c2 = 2 (cognitive and social pull).
  double c1 = 2.0;
  double c2 = 2.0;
  // Linear decrease is the paper-era standard; constriction needs c1 + c2 > 4 (use 2.05).
  InertiaSchedule inertia = InertiaSchedule::kLinear;
  // 0.9 -> 0.4: Shi & Eberhart's values, widely reused.
  double inertia_start = 0.9;
  double inertia_end = 0.4;
  // Maximum |v| per component, as a fraction of the unit box. With c1 = c2 = 2 and w = 0.9
  // unclamped velocities grow without bound; 0.2 lets a particle cross the box in five
  // steps yet keeps it from bouncing wall to wall.
  double velocity_clamp = 0.2;
  // Reflect by default: clamping piles particles on the walls (every overshoot lands on the
  // same face), reflection keeps them inside where the swarm can still sample.
  BoundHandling bounds = BoundHandling::kReflect;
  // Social term: the global best, a ring of neighbours (lbest), which spreads a good point
  // through the swarm more slowly and so keeps several basins explored longer, or a ring
  // growing into the global best (the default; see above).
  SwarmTopology topology = SwarmTopology::kGrowingRing;
  // Ring radius: each particle sees this many neighbours on each side (kRing, and the start
  // of kGrowingRing).
  std::size_t neighbours = 2;
  // kGrowingRing: the radius grows linearly from `neighbours` at growth_start to the whole
  // swarm at growth_end (fractions of the run); from there on the swarm is global-best.
  double growth_start = 0.3;
  double growth_end = 1.0;

  OptionIssues validate() const;
};

// Clerc's constriction factor for phi = c1 + c2 (requires phi > 4).
double constriction_factor(double phi);

// Throws std::invalid_argument listing every issue if options or stop are invalid.
Summary minimize_pso(const Problem& problem, const PsoOptions& options, const StoppingCriteria& stop,
                     std::uint64_t seed);

namespace detail {

struct RefineOutcome {
  bool ran = false;             // a local search was started
  bool improved = false;        // it replaced the global best
  std::size_t evaluations = 0;  // what it spent
  // The descent was cut short by its iteration limit while still improving: the global
  // best counts as updated again, so the next iteration resumes the descent.
  bool resume = false;
};

// Called after every iteration in which the global best was updated (the paper's flag: by
// the swarm, or by a previous refinement that asked to resume). May replace (best_unit,
// best_cost) by a better point.
using GlobalBestRefiner =
    std::function<RefineOutcome(CountedObjective& objective, Eigen::VectorXd& best_unit, double& best_cost)>;

// The swarm loop shared by pso and hpso; `refiner` may be empty.
Summary run_swarm(const Problem& problem, const PsoOptions& options, const StoppingCriteria& stop, std::uint64_t seed,
                  const std::string& name, const GlobalBestRefiner& refiner);

}  // namespace detail
}  // namespace ladrc::optimizer

#include "optimizer/hpso.hpp"

#include <memory>
#include <stdexcept>

namespace ladrc::optimizer {

Summary minimize_hpso(const Problem& problem, const HpsoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed) {
  const OptionIssues issues = options.refinement.validate();
  if (!issues.empty()) throw std::invalid_argument("hpso: invalid options: " + join(issues));

  const HpsoRefinement& refinement = options.refinement;
  const SteepestDescentOptions descent = refinement.descent;
  const double target = stop.target;
  const bool resume = refinement.resume_descent;
  const double share = refinement.descent_share;
  const bool carry = refinement.carry_step;
  // Shared by the copies std::function may make of the refiner: what the descents have
  // spent, and the step length to start the next one with.
  struct Memory {
    std::size_t spent = 0;
    double next_step = 0.0;  // 0 = initial_step
  };
  auto memory = std::make_shared<Memory>();
  detail::GlobalBestRefiner refine = [descent, target, resume, share, carry, memory](
                                         CountedObjective& objective, Eigen::VectorXd& best_unit, double& best_cost) {
    detail::RefineOutcome outcome;
    if (objective.exhausted()) return outcome;
    DescentLimits limits{target, carry ? memory->next_step : 0.0, 0};
    if (share < 1.0) {
      // The descents' allowance so far; a descent that would need more stops at it.
      const double allowance = share * double(objective.evaluations()) - double(memory->spent);
      if (allowance < 1.0) return outcome;
      limits.max_evaluations = std::size_t(allowance);
    }
    const DescentResult r = descend(objective, best_unit, best_cost, descent, limits);
    memory->spent += r.evaluations;
    if (carry && r.last_step > 0.0) memory->next_step = r.last_step / descent.backtrack;
    outcome.ran = true;
    outcome.evaluations = r.evaluations;
    if (r.cost < best_cost) {
      best_unit = r.x;
      best_cost = r.cost;
      outcome.improved = true;
      outcome.resume = resume && r.reason == StopReason::kMaxIterations;
    }
    return outcome;
  };
  return detail::run_swarm(problem, options.swarm, stop, seed, "hpso", refine);
}

}  // namespace ladrc::optimizer

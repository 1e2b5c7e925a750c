#include "optimizer/hpso.hpp"

#include <stdexcept>

namespace ladrc::optimizer {

Summary minimize_hpso(const Problem& problem, const HpsoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed) {
  OptionIssues issues;
  append_prefixed(issues, options.descent.validate(), "sd");
  if (!issues.empty()) throw std::invalid_argument("hpso: invalid options: " + join(issues));

  const SteepestDescentOptions descent = options.descent;
  const double target = stop.target_cost;
  const bool resume = options.resume_descent;
  detail::GlobalBestRefiner refine = [descent, target, resume](CountedObjective& objective, Eigen::VectorXd& best_unit,
                                                       double& best_cost) {
    detail::RefineOutcome outcome;
    if (objective.exhausted()) return outcome;
    const DescentResult r = descend(objective, best_unit, best_cost, descent, target);
    outcome.ran = true;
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

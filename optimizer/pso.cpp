#include "optimizer/pso.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "optimizer/random_stream.hpp"
#include "optimizer/run_recorder.hpp"

namespace ladrc::optimizer {

OptionIssues PsoOptions::validate() const {
  OptionIssues issues;
  if (swarm_size < 2) issues.push_back({"swarm_size", issue_value(swarm_size), "must be >= 2"});
  if (!(c1 >= 0.0 && std::isfinite(c1))) issues.push_back({"c1", issue_value(c1), "must be finite and >= 0"});
  if (!(c2 >= 0.0 && std::isfinite(c2))) issues.push_back({"c2", issue_value(c2), "must be finite and >= 0"});
  if (inertia == InertiaSchedule::kConstriction && !(c1 + c2 > 4.0)) {
    issues.push_back({"c1 + c2", issue_value(c1 + c2), "must be > 4 with constriction (e.g. c1 = c2 = 2.05)"});
  }
  if (inertia == InertiaSchedule::kLinear) {
    if (!(inertia_start >= 0.0 && inertia_start < 1.5)) {
      issues.push_back({"inertia_start", issue_value(inertia_start), "must be in [0, 1.5)"});
    }
    if (!(inertia_end >= 0.0 && inertia_end < 1.5)) {
      issues.push_back({"inertia_end", issue_value(inertia_end), "must be in [0, 1.5)"});
    }
  }
  if (topology != SwarmTopology::kGlobal && (neighbours == 0 || 2 * neighbours + 1 > swarm_size)) {
    issues.push_back({"neighbours", issue_value(neighbours), "must be >= 1 with 2 neighbours + 1 <= swarm_size"});
  }
  if (!(growth_start >= 0.0 && growth_start < 1.0)) {
    issues.push_back({"growth_start", issue_value(growth_start), "must be in [0, 1)"});
  }
  if (!(growth_end > growth_start && growth_end <= 1.0)) {
    issues.push_back({"growth_end", issue_value(growth_end), "must be in (growth_start, 1]"});
  }
  if (!(velocity_clamp > 0.0 && velocity_clamp <= 1.0)) {
    issues.push_back({"velocity_clamp", issue_value(velocity_clamp),
                      "must be in (0, 1] (fraction of the unit box; > 1 could jump past a reflection)"});
  }
  return issues;
}

double constriction_factor(double phi) { return 2.0 / std::abs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi)); }

namespace detail {
namespace {

// Puts x back in [0,1] after a move. |v| <= 1 and x in [0,1] before the move, so one
// reflection is enough; the final clamp only guards against rounding.
void apply_bounds(BoundHandling mode, double& x, double& v) {
  if (x < 0.0 || x > 1.0) {
    if (mode == BoundHandling::kReflect) {
      x = x < 0.0 ? -x : 2.0 - x;
      v = -v;
    } else {
      x = x < 0.0 ? 0.0 : 1.0;
      v = 0.0;
    }
  }
  x = std::clamp(x, 0.0, 1.0);
}

}  // namespace

Summary run_swarm(const Problem& problem, const PsoOptions& options, const StoppingCriteria& stop, std::uint64_t seed,
                  const std::string& name, const GlobalBestRefiner& refiner) {
  OptionIssues issues;
  append_prefixed(issues, options.validate(), "pso");
  append_prefixed(issues, stop.validate(), "stop");
  if (!issues.empty()) throw std::invalid_argument(name + ": invalid options: " + join(issues));

  const Eigen::Index d = Eigen::Index(problem.dim());
  const Eigen::Index n = Eigen::Index(options.swarm_size);
  const double vmax = options.velocity_clamp;
  CountedObjective objective(problem, stop.budget);
  RunRecorder recorder(stop, objective);

  Eigen::MatrixXd x(d, n), v(d, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    RandomStream stream(seed, 0, std::uint64_t(i), StreamPurpose::kSwarmInit);
    for (Eigen::Index k = 0; k < d; ++k) x(k, i) = stream.uniform();
    for (Eigen::Index k = 0; k < d; ++k) v(k, i) = stream.uniform(-vmax, vmax);
  }
  Eigen::MatrixXd pbest = x;
  std::vector<double> pbest_cost(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  Eigen::VectorXd gbest = x.col(0);
  double gbest_cost = std::numeric_limits<double>::infinity();
  Eigen::Index gbest_owner = 0;  // the particle whose evaluation set gbest
  std::vector<double> costs(static_cast<std::size_t>(n));
  std::size_t searches = 0, improvements = 0, local_evaluations = 0;
  bool resume_refinement = false;
  const double chi =
      options.inertia == InertiaSchedule::kConstriction ? constriction_factor(options.c1 + options.c2) : 1.0;

  // Ring topology: the index of the best personal best around each particle, refreshed
  // before each velocity update from the previous iteration's personal bests (synchronous,
  // like the global best).
  const bool ring = options.topology != SwarmTopology::kGlobal;
  std::vector<Eigen::Index> social(static_cast<std::size_t>(n), 0);

  StopReason reason = StopReason::kMaxIterations;
  for (std::uint64_t iteration = 0;; ++iteration) {
    if (iteration > 0) {
      const double w = options.inertia_start + (options.inertia_end - options.inertia_start) * recorder.progress();
      if (ring) {
        Eigen::Index neighbours = Eigen::Index(options.neighbours);
        if (options.topology == SwarmTopology::kGrowingRing) {
          // Radius n/2 covers the whole swarm: the growing ring ends as the global best.
          const double g = std::clamp(
              (recorder.progress() - options.growth_start) / (options.growth_end - options.growth_start), 0.0, 1.0);
          const double r = double(options.neighbours) + (double(n / 2) - double(options.neighbours)) * g;
          neighbours = std::min(Eigen::Index(n / 2), Eigen::Index(std::lround(r)));
        }
        for (Eigen::Index i = 0; i < n; ++i) {
          Eigen::Index best = i;
          for (Eigen::Index o = -neighbours; o <= neighbours; ++o) {
            const Eigen::Index j = ((i + o) % n + n) % n;
            if (pbest_cost[std::size_t(j)] < pbest_cost[std::size_t(best)]) best = j;
          }
          social[std::size_t(i)] = best;
        }
      }
      for (Eigen::Index i = 0; i < n; ++i) {
        RandomStream stream(seed, iteration, std::uint64_t(i), StreamPurpose::kVelocityUpdate);
        // pbest is column-major: a column's coefficients are contiguous.
        const double* attractor = ring ? pbest.col(social[std::size_t(i)]).data() : gbest.data();
        for (Eigen::Index k = 0; k < d; ++k) {
          const double r1 = stream.uniform();
          const double r2 = stream.uniform();
          const double pull = options.c1 * r1 * (pbest(k, i) - x(k, i)) + options.c2 * r2 * (attractor[k] - x(k, i));
          double vk = options.inertia == InertiaSchedule::kConstriction ? chi * (v(k, i) + pull) : w * v(k, i) + pull;
          vk = std::clamp(vk, -vmax, vmax);
          double xk = x(k, i) + vk;
          apply_bounds(options.bounds, xk, vk);
          x(k, i) = xk;
          v(k, i) = vk;
        }
      }
    }

    const std::size_t evaluated = objective.evaluate(x, costs);
    bool improved = false;
    for (std::size_t i = 0; i < evaluated; ++i) {
      const Eigen::Index ii = Eigen::Index(i);
      if (costs[i] < pbest_cost[i]) {
        pbest_cost[i] = costs[i];
        pbest.col(ii) = x.col(ii);
      }
      if (costs[i] < gbest_cost) {
        gbest_cost = costs[i];
        gbest = x.col(ii);
        gbest_owner = ii;
        improved = true;
      }
    }
    if ((improved || resume_refinement) && refiner && !recorder.target_reached()) {
      const RefineOutcome outcome = refiner(objective, gbest, gbest_cost);
      // In a ring nobody follows gbest itself: the refined point becomes the personal best
      // of the particle that found gbest, so that its neighbours are pulled to it.
      if (ring && outcome.improved) {
        pbest.col(gbest_owner) = gbest;
        pbest_cost[std::size_t(gbest_owner)] = gbest_cost;
      }
      searches += outcome.ran ? 1 : 0;
      local_evaluations += outcome.evaluations;
      improvements += outcome.improved ? 1 : 0;
      resume_refinement = outcome.resume;
    }

    if (auto why = recorder.end_iteration(std::span<const double>(costs.data(), evaluated))) {
      reason = *why;
      break;
    }
  }
  Summary summary = recorder.finish(name, reason);
  summary.local_searches = searches;
  summary.local_improvements = improvements;
  summary.local_evaluations = local_evaluations;
  return summary;
}

}  // namespace detail

Summary minimize_pso(const Problem& problem, const PsoOptions& options, const StoppingCriteria& stop,
                     std::uint64_t seed) {
  return detail::run_swarm(problem, options, stop, seed, "pso", {});
}

}  // namespace ladrc::optimizer

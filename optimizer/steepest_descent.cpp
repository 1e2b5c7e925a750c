#include "optimizer/steepest_descent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "optimizer/random_stream.hpp"
#include "optimizer/run_recorder.hpp"

namespace ladrc::optimizer {

OptionIssues SteepestDescentOptions::validate() const {
  OptionIssues issues;
  if (!(initial_step > 0.0 && initial_step <= 2.0)) {
    issues.push_back({"initial_step", issue_value(initial_step),
                      "must be in (0, 2] (unit-box distance; the box diagonal is sqrt(d))"});
  }
  if (descent_iterations == 0) issues.push_back({"descent_iterations", "0", "must be >= 1"});
  if (!(fd_step > 0.0 && fd_step <= 0.1)) {
    issues.push_back({"fd_step", issue_value(fd_step), "must be in (0, 0.1] (unit coordinates)"});
  }
  if (!(armijo > 0.0 && armijo < 1.0)) issues.push_back({"armijo", issue_value(armijo), "must be in (0, 1)"});
  if (!(backtrack > 0.0 && backtrack < 1.0)) {
    issues.push_back({"backtrack", issue_value(backtrack), "must be in (0, 1)"});
  }
  if (max_backtracks == 0) issues.push_back({"max_backtracks", "0", "must be >= 1"});
  if (!(gradient_tolerance >= 0.0)) {
    issues.push_back({"gradient_tolerance", issue_value(gradient_tolerance), "must be >= 0"});
  }
  if (!(step_tolerance >= 0.0)) issues.push_back({"step_tolerance", issue_value(step_tolerance), "must be >= 0"});
  if (!(cost_tolerance >= 0.0)) issues.push_back({"cost_tolerance", issue_value(cost_tolerance), "must be >= 0"});
  if (descent_expansions > 60) {
    issues.push_back({"descent_expansions", issue_value(descent_expansions),
                      "must be <= 60 (the step is capped at initial_step anyway)"});
  }
  return issues;
}

namespace {

// Fills the FD points as one batch and returns the gradient, or false if the budget cannot
// pay for the whole batch (a partial gradient is useless, so nothing is evaluated).
bool fd_gradient(CountedObjective& objective, std::size_t allowed, const Eigen::VectorXd& x, double cost,
                 const SteepestDescentOptions& options, Eigen::VectorXd& gradient) {
  const Eigen::Index d = x.size();
  const bool central = options.gradient == GradientScheme::kCentral;
  const Eigen::Index per_dim = central ? 2 : 1;
  if (allowed < std::size_t(per_dim * d)) return false;

  const double h = options.fd_step;
  Eigen::MatrixXd points(d, per_dim * d);
  std::vector<double> hi(static_cast<std::size_t>(d)), lo(static_cast<std::size_t>(d));
  for (Eigen::Index i = 0; i < d; ++i) {
    double a = x[i], b = x[i];
    if (central) {
      a = std::max(0.0, x[i] - h);
      b = std::min(1.0, x[i] + h);
    } else if (x[i] + h <= 1.0) {
      b = x[i] + h;
    } else {
      a = x[i] - h;  // backward difference at the upper wall
    }
    lo[std::size_t(i)] = a;
    hi[std::size_t(i)] = b;
    points.col(per_dim * i) = x;
    points(i, per_dim * i) = central ? b : (b != x[i] ? b : a);
    if (central) {
      points.col(2 * i + 1) = x;
      points(i, 2 * i + 1) = a;
    }
  }
  std::vector<double> costs(static_cast<std::size_t>(points.cols()));
  objective.evaluate(points, costs);

  gradient.resize(d);
  for (Eigen::Index i = 0; i < d; ++i) {
    const std::size_t k = std::size_t(i);
    if (central) {
      gradient[i] = (costs[2 * k] - costs[2 * k + 1]) / (hi[k] - lo[k]);
    } else if (hi[k] != x[i]) {
      gradient[i] = (costs[k] - cost) / (hi[k] - x[i]);
    } else {
      gradient[i] = (cost - costs[k]) / (x[i] - lo[k]);
    }
  }
  return true;
}

}  // namespace

DescentResult descend(CountedObjective& objective, const Eigen::VectorXd& x0, double cost0,
                      const SteepestDescentOptions& options, const DescentLimits& limits) {
  DescentResult result{x0, cost0, 0, 0, 0.0, StopReason::kMaxIterations, {}};
  Eigen::VectorXd& x = result.x;
  double& cost = result.cost;
  const double target_cost = limits.target_cost;
  double t0 = limits.first_step > 0.0 ? std::min(limits.first_step, options.initial_step) : options.initial_step;
  Eigen::VectorXd gradient;
  const std::size_t evaluations0 = objective.evaluations();
  // Evaluations this descent may still spend: the budget's and its own limit's.
  auto allowed = [&] {
    const std::size_t left = objective.remaining();
    if (limits.max_evaluations == 0) return left;
    const std::size_t spent = objective.evaluations() - evaluations0;
    return std::min(left, limits.max_evaluations > spent ? limits.max_evaluations - spent : std::size_t(0));
  };

  auto stop = [&](StopReason reason, std::string message) {
    result.evaluations = objective.evaluations() - evaluations0;
    result.reason = reason;
    result.message = std::move(message);
    return result;
  };

  for (std::size_t it = 0; it < options.descent_iterations; ++it) {
    if (cost <= target_cost) return stop(StopReason::kTargetReached, "target reached");
    if (!fd_gradient(objective, allowed(), x, cost, options, gradient)) {
      return stop(StopReason::kMaxEvaluations, "budget too small for the next gradient");
    }

    // Projected gradient: a component pushing out through a wall we sit on cannot be
    // followed, so it takes no part in the direction or the convergence test.
    Eigen::VectorXd projected = gradient;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if ((x[i] <= 0.0 && gradient[i] > 0.0) || (x[i] >= 1.0 && gradient[i] < 0.0)) projected[i] = 0.0;
    }
    const double norm = projected.norm();
    if (!(norm > options.gradient_tolerance)) {
      // !(>) also catches a NaN norm (inf - inf in a penalised gradient): nothing to follow.
      return stop(StopReason::kConverged, "projected gradient norm below tolerance");
    }
    const Eigen::VectorXd direction = -projected / norm;

    bool accepted = false;
    double t = t0;
    const Eigen::VectorXd start = x;
    for (std::size_t bt = 0; bt < options.max_backtracks; ++bt, t *= options.backtrack) {
      const Eigen::VectorXd y = (start + t * direction).cwiseMax(0.0).cwiseMin(1.0);
      const Eigen::VectorXd step = y - start;
      if (step.norm() < options.step_tolerance) break;
      double trial = 0.0;
      if (allowed() == 0 || !objective.evaluate_one(y, trial)) {
        result.iterations = it;
        return stop(StopReason::kMaxEvaluations, "budget spent in the line search");
      }
      if (trial <= cost + options.armijo * gradient.dot(step)) {
        const double previous = cost;
        x = y;
        cost = trial;
        accepted = true;
        // Growth: the first trial was accepted, so the step may be too short; walk on along
        // the same direction while longer steps keep lowering the cost.
        if (bt == 0) {
          for (std::size_t e = 0; e < options.descent_expansions && t < options.initial_step; ++e) {
            const double longer = std::min(options.initial_step, t / options.backtrack);
            const Eigen::VectorXd z = (start + longer * direction).cwiseMax(0.0).cwiseMin(1.0);
            if ((z - x).norm() < options.step_tolerance) break;
            double further = 0.0;
            if (allowed() == 0 || !objective.evaluate_one(z, further)) break;  // the next gradient check ends the run
            if (!(further < cost)) break;
            x = z;
            cost = further;
            t = longer;
          }
        }
        const double decrease = previous - cost;
        result.last_step = t;
        t0 = std::min(options.initial_step, t / options.backtrack);
        result.iterations = it + 1;
        if (options.cost_tolerance > 0.0 && decrease <= options.cost_tolerance * std::max(1.0, std::abs(previous))) {
          return stop(StopReason::kConverged, "relative decrease below cost tolerance");
        }
        break;
      }
    }
    if (!accepted) {
      result.iterations = it;
      return stop(StopReason::kConverged, "line search found no sufficient decrease");
    }
  }
  if (cost <= target_cost) return stop(StopReason::kTargetReached, "target reached");
  return stop(StopReason::kMaxIterations, "descent iteration limit");
}

Summary minimize_steepest_descent(const Problem& problem, const SteepestDescentOptions& options,
                                  const StoppingCriteria& stop, std::uint64_t seed) {
  OptionIssues issues;
  append_prefixed(issues, options.validate(), "sd");
  append_prefixed(issues, stop.validate(), "stop");
  if (!issues.empty()) throw std::invalid_argument("sd: invalid options: " + join(issues));

  CountedObjective objective(problem, stop.budget);
  RunRecorder recorder(stop, objective);
  const std::size_t d = problem.dim();
  std::size_t searches = 0, improvements = 0, local_evaluations = 0;
  StopReason reason = StopReason::kMaxIterations;

  for (std::size_t start = 0;; ++start) {
    RandomStream stream(seed, start, 0, StreamPurpose::kMultiStart);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(Eigen::Index(d));
    for (std::size_t i = 0; i < d; ++i) x[Eigen::Index(i)] = stream.uniform();
    double cost = 0.0;
    double final_cost = objective.best_cost();
    if (objective.evaluate_one(x, cost)) {
      const DescentResult r = descend(objective, x, cost, options, DescentLimits{stop.target, 0.0, 0});
      ++searches;
      local_evaluations += r.evaluations;
      if (r.cost < cost) ++improvements;
      final_cost = r.cost;
    }
    if (auto why = recorder.end_iteration_with_mean(final_cost)) {
      reason = *why;
      break;
    }
  }
  Summary summary = recorder.finish("sd", reason);
  summary.local_searches = searches;
  summary.local_improvements = improvements;
  summary.local_evaluations = local_evaluations;
  return summary;
}

}  // namespace ladrc::optimizer

#include "optimizer/nlopt_adapter.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "optimizer/counted_objective.hpp"
#include "optimizer/random_stream.hpp"
#include "optimizer/run_recorder.hpp"

namespace ladrc::optimizer {
namespace {

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = char(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// nullopt for an unknown name.
std::optional<nlopt_algorithm> find_algorithm(const std::string& name) {
  const int id = int(nlopt_algorithm_from_string(name.c_str()));
  if (id < 0 || id >= int(NLOPT_NUM_ALGORITHMS)) return std::nullopt;
  return nlopt_algorithm(id);
}

bool compiled_in(nlopt_algorithm a) {
  return std::string_view(nlopt_algorithm_name(a)).find("NOT COMPILED") == std::string_view::npos;
}

bool needs_local(nlopt_algorithm a) {
  return a == NLOPT_G_MLSL || a == NLOPT_G_MLSL_LDS || a == NLOPT_AUGLAG || a == NLOPT_AUGLAG_EQ;
}

// Algorithms this adapter refuses although NLopt lists them: LN_NEWUOA_BOUND solves its
// bound-constrained trust-region subproblem with MMA, which can loop forever without calling
// the objective (stevengj/nlopt#117, open in 2.7.1): a force_stop never reaches it, so a run
// hangs. Measured here on a shifted 10-d Rosenbrock with a budget of 2000.
std::optional<std::string> refusal(nlopt_algorithm a) {
  if (a == NLOPT_LN_NEWUOA_BOUND) {
    return "is refused: it can hang inside NLopt 2.7.1 (stevengj/nlopt#117); use LN_BOBYQA";
  }
  return std::nullopt;
}

// a * b, saturating at SIZE_MAX instead of wrapping.
std::size_t saturating_product(std::size_t a, std::size_t b) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return std::numeric_limits<std::size_t>::max();
  return a * b;
}

bool accepts_local(const std::string& name) {
  return name.find("MLSL") != std::string::npos || name.find("AUGLAG") != std::string::npos;
}

std::string effective_local(const NloptOptions& o) {
  if (!o.local_algorithm.empty()) return o.local_algorithm;
  const auto a = find_algorithm(o.algorithm);
  return a && needs_local(*a) ? "LN_BOBYQA" : "";
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using OptHandle = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

struct CallbackState {
  CountedObjective* objective = nullptr;
  RunRecorder* recorder = nullptr;
  nlopt_opt opt = nullptr;
  std::size_t per_iteration = 100;
  double fd_step = 1e-7;
  double target = -std::numeric_limits<double>::infinity();
  std::vector<double> block;  // costs of the current history block
  std::optional<StopReason> stop;
  std::string stop_message;  // detail for the summary; empty = the reason's default
  std::exception_ptr error;
};

void add_to_block(CallbackState& s, double cost) {
  s.block.push_back(cost);
  if (s.block.size() >= s.per_iteration) {
    auto why = s.recorder->end_iteration(s.block);
    s.block.clear();
    if (why && !s.stop) s.stop = why;
  }
}

double evaluate_for_nlopt(CallbackState& s, unsigned n, const double* x, double* grad) {
  const double refused = s.objective->has_best() ? s.objective->best_cost() : kNonFinitePenalty;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(Eigen::Index(n));
  for (unsigned i = 0; i < n; ++i) {
    // A NaN would pass std::clamp and then fail the box check as a logic_error, losing the
    // run; it is NLopt's failure (e.g. MMA's rho overflowing), so stop with what we have.
    if (!std::isfinite(x[i])) {
      s.stop = StopReason::kFailure;
      s.stop_message = "NLopt proposed a non-finite point (coordinate " + std::to_string(i) + "); stopped";
      if (grad != nullptr) std::fill(grad, grad + n, 0.0);
      return refused;
    }
    u[Eigen::Index(i)] = std::clamp(x[i], 0.0, 1.0);
  }

  if (grad == nullptr) {
    double cost = 0.0;
    if (!s.objective->evaluate_one(u, cost)) {
      s.stop = StopReason::kMaxEvaluations;
      return refused;
    }
    add_to_block(s, cost);
    if (cost <= s.target && !s.stop) s.stop = StopReason::kTargetReached;
    return cost;
  }

  // Forward differences: the point and its n neighbours in one batch.
  if (s.objective->remaining() < std::size_t(n) + 1) {
    // Not enough budget for a gradient: spend what is left on the point itself (so that even
    // a budget below d + 1 returns a best point) and stop.
    s.stop = StopReason::kMaxEvaluations;
    std::fill(grad, grad + n, 0.0);
    double cost = 0.0;
    if (!s.objective->evaluate_one(u, cost)) return refused;
    add_to_block(s, cost);
    return cost;
  }
  const Eigen::Index dim = Eigen::Index(n);
  Eigen::MatrixXd points(dim, dim + 1);
  std::vector<double> step(n);
  points.col(0) = u;
  for (unsigned i = 0; i < n; ++i) {
    const Eigen::Index ii = Eigen::Index(i);
    step[i] = u[ii] + s.fd_step <= 1.0 ? s.fd_step : -s.fd_step;
    points.col(ii + 1) = u;
    points(ii, ii + 1) = u[ii] + step[i];
  }
  std::vector<double> costs(static_cast<std::size_t>(n) + 1);
  s.objective->evaluate(points, costs);
  for (unsigned i = 0; i < n; ++i) grad[i] = (costs[i + 1] - costs[0]) / step[i];
  for (double c : costs) add_to_block(s, c);
  if (costs[0] <= s.target && !s.stop) s.stop = StopReason::kTargetReached;
  return costs[0];
}

// NLopt's C callback: nothing may escape it.
double nlopt_callback(unsigned n, const double* x, double* grad, void* data) {
  auto& s = *static_cast<CallbackState*>(data);
  if (s.stop || s.error) {
    nlopt_force_stop(s.opt);
    return s.objective->has_best() ? s.objective->best_cost() : kNonFinitePenalty;
  }
  try {
    const double cost = evaluate_for_nlopt(s, n, x, grad);
    if (s.stop) nlopt_force_stop(s.opt);
    return cost;
  } catch (...) {
    s.error = std::current_exception();
    nlopt_force_stop(s.opt);
    return kNonFinitePenalty;
  }
}

void check(nlopt_result r, const char* what) {
  if (r < 0) throw std::runtime_error(std::string("nlopt: ") + what + " failed: " + nlopt_result_to_string(r));
}

}  // namespace

bool is_nlopt_spec(std::string_view spec) { return spec.substr(0, 6) == "nlopt:"; }

bool parse_nlopt_spec(std::string_view spec, NloptOptions& options, std::string& error) {
  if (!is_nlopt_spec(spec)) {
    error = "expected 'nlopt:<ALGORITHM>' or 'nlopt:<ALGORITHM>+<LOCAL>', got '" + std::string(spec) + "'";
    return false;
  }
  const std::string body = upper(spec.substr(6));
  const auto plus = body.find('+');
  options.algorithm = body.substr(0, plus);
  options.local_algorithm = plus == std::string::npos ? "" : body.substr(plus + 1);
  if (options.algorithm.empty() || (plus != std::string::npos && options.local_algorithm.empty())) {
    error = "empty algorithm name in '" + std::string(spec) + "'";
    return false;
  }
  return true;
}

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> out;
  for (int i = 0; i < int(NLOPT_NUM_ALGORITHMS); ++i) {
    const auto a = nlopt_algorithm(i);
    if (compiled_in(a)) out.emplace_back(nlopt_algorithm_to_string(a));
  }
  return out;
}

OptionIssues NloptOptions::validate() const {
  OptionIssues issues;
  const auto a = find_algorithm(algorithm);
  if (!a) {
    issues.push_back({"algorithm", algorithm, "is not an NLopt algorithm name (e.g. GN_CRS2_LM, LN_BOBYQA)"});
  } else if (!compiled_in(*a)) {
    issues.push_back({"algorithm", algorithm, "is not compiled into this NLopt build"});
  } else if (const auto why = refusal(*a)) {
    issues.push_back({"algorithm", algorithm, *why});
  }
  if (!local_algorithm.empty()) {
    const auto l = find_algorithm(local_algorithm);
    if (!l) {
      issues.push_back({"local_algorithm", local_algorithm, "is not an NLopt algorithm name"});
    } else if (!compiled_in(*l)) {
      issues.push_back({"local_algorithm", local_algorithm, "is not compiled into this NLopt build"});
    } else if (needs_local(*l)) {
      issues.push_back({"local_algorithm", local_algorithm, "must itself be a plain algorithm (no sub-algorithm)"});
    } else if (const auto why = refusal(*l)) {
      issues.push_back({"local_algorithm", local_algorithm, *why});
    }
    if (a && !accepts_local(algorithm)) {
      issues.push_back({"local_algorithm", local_algorithm, "only MLSL and AUGLAG variants take a local optimiser"});
    }
  }
  if (evaluations_per_iteration == 0) issues.push_back({"evaluations_per_iteration", "0", "must be >= 1"});
  if (!(xtol_rel >= 0.0)) issues.push_back({"xtol_rel", issue_value(xtol_rel), "must be >= 0"});
  if (!(ftol_rel >= 0.0)) issues.push_back({"ftol_rel", issue_value(ftol_rel), "must be >= 0"});
  if (!(local_xtol_rel >= 0.0)) issues.push_back({"local_xtol_rel", issue_value(local_xtol_rel), "must be >= 0"});
  if (!(local_ftol_rel >= 0.0)) issues.push_back({"local_ftol_rel", issue_value(local_ftol_rel), "must be >= 0"});
  if (!(fd_step > 0.0 && fd_step <= 0.1)) issues.push_back({"fd_step", issue_value(fd_step), "must be in (0, 0.1]"});
  return issues;
}

std::string NloptOptions::canonical_name() const {
  const std::string local = effective_local(*this);
  return "nlopt:" + algorithm + (local.empty() ? "" : "+" + local);
}

Summary minimize_nlopt(const Problem& problem, const NloptOptions& options, const StoppingCriteria& stop,
                       std::uint64_t seed) {
  OptionIssues issues;
  append_prefixed(issues, options.validate(), "nlopt");
  append_prefixed(issues, stop.validate(), "stop");
  if (!issues.empty()) throw std::invalid_argument("nlopt: invalid options: " + join(issues));

  const unsigned d = unsigned(problem.dim());
  const std::string name = options.canonical_name();
  CountedObjective objective(problem, stop.budget);
  RunRecorder recorder(stop, objective);

  OptHandle opt(nlopt_create(*find_algorithm(options.algorithm), d));
  if (!opt) throw std::runtime_error("nlopt: could not create " + options.algorithm);
  const std::vector<double> lower(d, 0.0), upper(d, 1.0);
  check(nlopt_set_lower_bounds(opt.get(), lower.data()), "set_lower_bounds");
  check(nlopt_set_upper_bounds(opt.get(), upper.data()), "set_upper_bounds");

  // maxeval: the budget, capped by the iteration limit in evaluation units (saturating: a
  // wrapped product could be 0, which NLopt reads as "no limit"). A limit beyond NLopt's int
  // is left to the callback, which enforces both limits itself.
  std::size_t maxeval = std::numeric_limits<std::size_t>::max();
  if (stop.budget > 0) maxeval = std::min(maxeval, stop.budget);
  if (stop.iterations > 0) {
    maxeval = std::min(maxeval, saturating_product(stop.iterations, options.evaluations_per_iteration));
  }
  if (maxeval <= std::size_t(std::numeric_limits<int>::max())) {
    check(nlopt_set_maxeval(opt.get(), int(maxeval)), "set_maxeval");
  }
  if (std::isfinite(stop.target)) check(nlopt_set_stopval(opt.get(), stop.target), "set_stopval");
  // An explicit (disabled) absolute x tolerance: NLopt 2.7.1 allocates xtol_abs lazily and
  // GN_MLSL without a local optimiser copies it from a null pointer (segfault) otherwise.
  check(nlopt_set_xtol_abs1(opt.get(), 0.0), "set_xtol_abs1");
  if (options.xtol_rel > 0.0) check(nlopt_set_xtol_rel(opt.get(), options.xtol_rel), "set_xtol_rel");
  if (options.ftol_rel > 0.0) check(nlopt_set_ftol_rel(opt.get(), options.ftol_rel), "set_ftol_rel");
  if (options.population > 0) check(nlopt_set_population(opt.get(), unsigned(options.population)), "set_population");

  CallbackState state;
  state.objective = &objective;
  state.recorder = &recorder;
  state.opt = opt.get();
  state.per_iteration = options.evaluations_per_iteration;
  state.fd_step = options.fd_step;
  state.target = stop.target;

  const std::string local_name = effective_local(options);
  if (!local_name.empty()) {
    OptHandle local(nlopt_create(*find_algorithm(local_name), d));
    if (!local) throw std::runtime_error("nlopt: could not create local " + local_name);
    check(nlopt_set_xtol_rel(local.get(), options.local_xtol_rel), "local set_xtol_rel");
    check(nlopt_set_ftol_rel(local.get(), options.local_ftol_rel), "local set_ftol_rel");
    check(nlopt_set_local_optimizer(opt.get(), local.get()), "set_local_optimizer");  // NLopt copies it
  }
  // NLopt copies the local optimiser and runs it on the outer objective and box; a
  // force_stop on the outer optimiser reaches the subsidiary run as well.
  check(nlopt_set_min_objective(opt.get(), &nlopt_callback, &state), "set_min_objective");

  std::vector<double> x0(d);
  RandomStream start(seed, 0, 0, StreamPurpose::kNloptStart);
  for (double& xi : x0) xi = start.uniform();
  {
    std::uint64_t mix = seed ^ static_cast<std::uint64_t>(StreamPurpose::kNloptSeed);
    nlopt_srand(static_cast<unsigned long>(splitmix64(mix)));
  }

  double minf = 0.0;
  const nlopt_result result = nlopt_optimize(opt.get(), x0.data(), &minf);
  if (state.error) std::rethrow_exception(state.error);
  if (objective.evaluations() == 0 && result < 0) {
    // NLopt refused before evaluating anything (e.g. NEWUOA in one dimension, a population
    // that does not fit in memory): there is no best point to report, so this is an error.
    const char* detail = nlopt_get_errmsg(opt.get());
    const std::string what = name + " refused the problem (dimension " + std::to_string(d) +
                             ") before any evaluation: " + nlopt_result_to_string(result) +
                             (detail ? std::string(" (") + detail + ")" : std::string());
    if (result == NLOPT_INVALID_ARGS) throw std::invalid_argument(what);
    throw std::runtime_error(what);
  }
  if (!state.block.empty()) {
    auto why = recorder.end_iteration(state.block);
    if (why && !state.stop) state.stop = why;
  }

  StopReason reason = StopReason::kFailure;
  std::string message;
  if (state.stop) {
    reason = *state.stop;
    message = state.stop_message;
  } else {
    switch (result) {
      case NLOPT_STOPVAL_REACHED:
        reason = StopReason::kTargetReached;
        break;
      case NLOPT_MAXEVAL_REACHED:
        reason = objective.exhausted() ? StopReason::kMaxEvaluations : StopReason::kMaxIterations;
        break;
      case NLOPT_SUCCESS:
      case NLOPT_FTOL_REACHED:
      case NLOPT_XTOL_REACHED:
        reason = StopReason::kConverged;
        message = std::string("NLopt ") + nlopt_result_to_string(result);
        break;
      case NLOPT_ROUNDOFF_LIMITED:
        reason = StopReason::kConverged;
        message = "NLopt ROUNDOFF_LIMITED: no further progress possible at double precision";
        break;
      default:
        reason = StopReason::kFailure;
        message = std::string("NLopt returned ") + nlopt_result_to_string(result);
        break;
    }
  }
  return recorder.finish(name, reason, message);
}

}  // namespace ladrc::optimizer

#pragma once
// Every enum of the optimiser library and its string form, in one place, so that the CLI,
// job files, JSON output and docs spell each value the same way.
//
// `to_string` returns the canonical lower-case name; `parse_*` accepts exactly that name and
// returns std::nullopt for anything else (callers turn that into an input error naming the
// field). `*_names()` lists the accepted names for error messages and --help.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ladrc::optimizer {

// How a normalised coordinate u in [0,1] maps to the user's [lower, upper].
enum class Scaling {
  kLinear,  // x = lower + u (upper - lower)
  kLog,     // x = lower (upper/lower)^u; requires lower > 0 (bandwidths spanning decades)
};

// Why a run ended.
enum class StopReason {
  kMaxIterations,   // the iteration limit was reached
  kMaxEvaluations,  // the evaluation budget is spent
  kTargetReached,   // best cost <= target cost
  kStalled,         // no improvement for `stall_iterations` iterations
  kConverged,       // the method's own tolerance (gradient, step, NLopt ftol/xtol) was met
  kFailure,         // the method gave up (e.g. an NLopt failure code); see Summary::message
};

// PSO inertia weight schedule.
enum class InertiaSchedule {
  kLinear,        // w falls linearly from inertia_start to inertia_end over the run
  kConstriction,  // Clerc's constriction factor chi(c1 + c2) replaces the inertia weight
};

// What happens to a particle that would leave the unit box.
enum class BoundHandling {
  kReflect,  // mirror the position at the wall and reverse that velocity component
  kClamp,    // put the position on the wall and zero that velocity component
};

// Which best a particle is pulled to (the social term of the velocity update).
enum class SwarmTopology {
  kGlobal,       // the best of the whole swarm (gbest): fast, but the whole swarm follows one point
  kRing,         // the best of the particle and its `neighbours` on each side in index order (lbest)
  kGrowingRing,  // a ring whose radius grows linearly with the run's progress from
                 // `neighbours` to the whole swarm: lbest's exploration first, gbest's
                 // convergence last
};

// Finite-difference gradient used by steepest descent.
enum class GradientScheme {
  kCentral,  // (f(x+h) - f(x-h)) / 2h: 2d evaluations, error O(h^2)
  kForward,  // (f(x+h) - f(x)) / h: d evaluations, error O(h)
};

// Standard test functions (test_functions.hpp).
enum class TestFunction { kSphere, kRosenbrock, kRastrigin, kAckley, kGriewank };

std::string to_string(Scaling value);
std::string to_string(StopReason value);
std::string to_string(InertiaSchedule value);
std::string to_string(BoundHandling value);
std::string to_string(GradientScheme value);
std::string to_string(SwarmTopology value);
std::string to_string(TestFunction value);

std::optional<Scaling> parse_scaling(std::string_view name);
std::optional<StopReason> parse_stop_reason(std::string_view name);
std::optional<InertiaSchedule> parse_inertia_schedule(std::string_view name);
std::optional<BoundHandling> parse_bound_handling(std::string_view name);
std::optional<GradientScheme> parse_gradient_scheme(std::string_view name);
std::optional<SwarmTopology> parse_swarm_topology(std::string_view name);
std::optional<TestFunction> parse_test_function(std::string_view name);

std::vector<std::string> scaling_names();
std::vector<std::string> stop_reason_names();
std::vector<std::string> inertia_schedule_names();
std::vector<std::string> bound_handling_names();
std::vector<std::string> gradient_scheme_names();
std::vector<std::string> swarm_topology_names();
std::vector<std::string> test_function_names();

}  // namespace ladrc::optimizer

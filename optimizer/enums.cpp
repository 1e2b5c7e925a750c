#include "optimizer/enums.hpp"

#include <array>
#include <utility>

namespace ladrc::optimizer {
namespace {

// One table per enum: the only place a value's spelling is written.
template <typename E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

constexpr NameTable<Scaling, 2> kScaling{{{Scaling::kLinear, "linear"}, {Scaling::kLog, "log"}}};
constexpr NameTable<StopReason, 6> kStopReason{{{StopReason::kMaxIterations, "max_iterations"},
                                                {StopReason::kMaxEvaluations, "max_evaluations"},
                                                {StopReason::kTargetReached, "target_reached"},
                                                {StopReason::kStalled, "stalled"},
                                                {StopReason::kConverged, "converged"},
                                                {StopReason::kFailure, "failure"}}};
constexpr NameTable<InertiaSchedule, 2> kInertia{
    {{InertiaSchedule::kLinear, "linear"}, {InertiaSchedule::kConstriction, "constriction"}}};
constexpr NameTable<BoundHandling, 2> kBounds{{{BoundHandling::kReflect, "reflect"}, {BoundHandling::kClamp, "clamp"}}};
constexpr NameTable<GradientScheme, 2> kGradient{
    {{GradientScheme::kCentral, "central"}, {GradientScheme::kForward, "forward"}}};
constexpr NameTable<SwarmTopology, 3> kTopology{{{SwarmTopology::kGlobal, "global"},
                                                 {SwarmTopology::kRing, "ring"},
                                                 {SwarmTopology::kGrowingRing, "growing_ring"}}};
constexpr NameTable<TestFunction, 5> kTestFunction{{{TestFunction::kSphere, "sphere"},
                                                    {TestFunction::kRosenbrock, "rosenbrock"},
                                                    {TestFunction::kRastrigin, "rastrigin"},
                                                    {TestFunction::kAckley, "ackley"},
                                                    {TestFunction::kGriewank, "griewank"}}};

template <typename E, std::size_t N>
std::string name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [e, name] : table) {
    if (e == value) return name;
  }
  return "unknown";  // unreachable for a valid enumerator
}

template <typename E, std::size_t N>
std::optional<E> parse(const NameTable<E, N>& table, std::string_view text) {
  for (const auto& [e, name] : table) {
    if (text == name) return e;
  }
  return std::nullopt;
}

template <typename E, std::size_t N>
std::vector<std::string> names(const NameTable<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.second);
  return out;
}

}  // namespace

std::string to_string(Scaling value) { return name_of(kScaling, value); }
std::string to_string(StopReason value) { return name_of(kStopReason, value); }
std::string to_string(InertiaSchedule value) { return name_of(kInertia, value); }
std::string to_string(BoundHandling value) { return name_of(kBounds, value); }
std::string to_string(GradientScheme value) { return name_of(kGradient, value); }
std::string to_string(SwarmTopology value) { return name_of(kTopology, value); }
std::string to_string(TestFunction value) { return name_of(kTestFunction, value); }

std::optional<Scaling> parse_scaling(std::string_view name) { return parse(kScaling, name); }
std::optional<StopReason> parse_stop_reason(std::string_view name) { return parse(kStopReason, name); }
std::optional<InertiaSchedule> parse_inertia_schedule(std::string_view name) { return parse(kInertia, name); }
std::optional<BoundHandling> parse_bound_handling(std::string_view name) { return parse(kBounds, name); }
std::optional<GradientScheme> parse_gradient_scheme(std::string_view name) { return parse(kGradient, name); }
std::optional<SwarmTopology> parse_swarm_topology(std::string_view name) { return parse(kTopology, name); }
std::optional<TestFunction> parse_test_function(std::string_view name) { return parse(kTestFunction, name); }

std::vector<std::string> scaling_names() { return names(kScaling); }
std::vector<std::string> stop_reason_names() { return names(kStopReason); }
std::vector<std::string> inertia_schedule_names() { return names(kInertia); }
std::vector<std::string> bound_handling_names() { return names(kBounds); }
std::vector<std::string> gradient_scheme_names() { return names(kGradient); }
std::vector<std::string> swarm_topology_names() { return names(kTopology); }
std::vector<std::string> test_function_names() { return names(kTestFunction); }

}  // namespace ladrc::optimizer

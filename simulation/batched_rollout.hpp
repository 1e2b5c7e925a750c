#pragma once
// Several LADRC rollouts of one prepared scenario flown together, in structure-of-arrays
// form ("lanes"). A tuner's candidates differ only in their gains: they share the scenario's
// time line (references, noise, faults, disturbances), so every per-rollout quantity -- plant
// state, the nine observers, the fault processor, mixer, divergence guard, metrics -- becomes
// an array over lanes and a control period runs as vector instructions, sin/cos included
// (control/sin_cos.hpp).
//
// Same numbers as fly(): each lane performs the scalar path's floating-point operations in
// the same order, so fly_lanes(p, cascades, out) gives out[i] == fly(p, cascades[i]) bit for
// bit, final state included (tests/batched_rollout_test.cpp, on every shipped scenario). A
// tuner therefore gets the same costs whether a candidate is flown alone or in a batch, and
// the grouping can never make a result depend on the thread count.
//
// What runs per lane in scalar code: the event bookkeeping of step responses when a step
// starts, the square roots of the rotor speeds, and the rare lanes whose angles leave
// control/sin_cos.hpp's kernel range.
//
// Divergence: a lane whose state trips the guard is finished there -- its metrics are what
// fly() returns -- and from then on shadows a live lane (gains and state copied), so that it
// computes harmless numbers instead of overflowing; when every lane has diverged the flight
// stops. Nothing is allocated.

#include <span>

#include "control/ladrc_cascade.hpp"
#include "control/ladrc_gains.hpp"
#include "simulation/prepared_scenario.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc::simulation {

// Rollouts per lane group. Fixed, so that how a batch is grouped never depends on threads.
inline constexpr int kRolloutLanes = 8;
// A group with fewer candidates than this is flown one rollout at a time: a lane group costs
// the same whatever its fill, about five scalar rollouts on the SSE2 baseline
// (docs/benchmarks.md, "Lane-group fill").
inline constexpr int kMinLanesFilled = 6;

// Whether fly_lanes handles the scenario with these cascades: LADRC with zero-order-hold
// observers, and a fault processor (if any) with the scenario's mixer geometry. The Euler
// observer is only flown by fly().
bool lanes_support(const PreparedScenario& p, const control::LadrcCascade<double>& cascade);

// out[i] = fly(p, cascades[i]) for i < cascades.size(), 1 <= cascades.size() <= kRolloutLanes
// and out.size() >= cascades.size(). Requires lanes_support(p, cascades[i]) for every i.
void fly_lanes(const PreparedScenario& p, std::span<const control::LadrcCascade<double>> cascades,
               std::span<RolloutMetrics> out);

}  // namespace ladrc::simulation

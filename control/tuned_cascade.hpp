#pragma once
// From a generated gains.hpp to configured runtime objects in one call.
//
// `ladrc-tune tune` writes gains.hpp with no include (so any build can read it), holding
//   kTuned.sample_time     Ts the gains were tuned at [s]
//   kTuned.euler_observer  false: exact ZOH observer (the default); true: forward Euler
//   kTuned.airframe        the nominal model the job flew (fields of control::Airframe)
//   kTuned.loops[9]        {order, b0, w0, wc} per loop in control::Loop order
// These helpers read any struct of that shape, in double, and build the configuration in
// the scalar T the target runs (float on a microcontroller):
//
//   #include "gains.hpp"
//   #include "attributes.hpp"
#include "tuned_cascade.hpp"
//   ladrc::control::LadrcCascade<float> cascade;
//   if (!ladrc::control::configure_tuned(cascade, tuned_gains::kTuned)) { /* refuse to arm */ }
//
// The same configuration path as the simulator (control/airframe_config.hpp): limits and
// hover thrust from the airframe, the envelope defaults of CascadeLimits. The
// observers are discretised at the sample time given, the tuned one unless the caller
// passes its own rate (docs/integration.md: what changes then).
//
// Header-only, standard library only, no allocation, no exceptions: configuration fails by
// returning nullopt / false.

#include <cmath>
#include <optional>

#include "airframe.hpp"
#include "airframe_config.hpp"
#include "fault_processor.hpp"
#include "ladrc_cascade.hpp"
#include "ladrc_gains.hpp"
#include "loops.hpp"

namespace ladrc::control {

namespace detail {

// `config` when a fresh `Block` accepts it, so that nullopt means "this block would refuse it".
template <class Block, class Config>
std::optional<Config> accepted_by(const Config& config) {
  Block probe;
  if (!probe.configure(config)) return std::nullopt;
  return config;
}

}  // namespace detail

// The cascade configuration at the target's own sample time [s]. nullopt when a loop's
// order is not the one control::loop_order expects (a header from another layout), the
// airframe or the sample time is not finite and > 0, or a gain is refused by the cascade.
template <class T, class Tuned>
std::optional<CascadeConfig<T>> tuned_cascade_config(const Tuned& tuned, T sample_time) {
  const Airframe<T> airframe = Airframe<T>::from(tuned.airframe);
  if (!airframe.valid() || !(std::isfinite(sample_time) && sample_time > T(0))) return std::nullopt;
  LadrcGainSet<T> gains{};
  for (const Loop l : kAllLoops) {
    const auto& g = tuned.loops[loop_index(l)];
    if (g.order != loop_order(l)) return std::nullopt;
    gains[loop_index(l)] = {T(g.b0), T(g.w0), T(g.wc)};
  }
  const CascadeConfig<T> config =
      ladrc_cascade_config(airframe, gains, sample_time,
                           tuned.euler_observer ? EsoDiscretisation::kEuler : EsoDiscretisation::kZeroOrderHold);
  return detail::accepted_by<LadrcCascade<T>>(config);  // validated here too
}

// At the sample time the gains were tuned for.
template <class T, class Tuned>
std::optional<CascadeConfig<T>> tuned_cascade_config(const Tuned& tuned) {
  return tuned_cascade_config<T>(tuned, T(tuned.sample_time));
}

// Configures `cascade` (all or nothing: on false it keeps its previous configuration).
template <class T, class Tuned>
LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
bool configure_tuned(LadrcCascade<T>& cascade, const Tuned& tuned) {
  const std::optional<CascadeConfig<T>> config = tuned_cascade_config<T>(tuned);
  return config && cascade.configure(*config);
}

template <class T, class Tuned>
LADRC_NODISCARD("on false the previous configuration (or none) stays in force: refuse to fly")
bool configure_tuned(LadrcCascade<T>& cascade, const Tuned& tuned, T sample_time) {
  const std::optional<CascadeConfig<T>> config = tuned_cascade_config<T>(tuned, sample_time);
  return config && cascade.configure(*config);
}

// The inverse mixer's geometry of the tuned airframe (nominal: what the simulator allocates
// with).
template <class T, class Tuned>
MixerGeometry<T> tuned_mixer(const Tuned& tuned) {
  return Airframe<T>::from(tuned.airframe).mixer();
}

// The fault processor (control/fault_processor.hpp) on the tuned airframe with its default
// filter, at the sample time given; nullopt when the processor refuses it.
template <class T, class Tuned>
std::optional<FaultProcessorConfig<T>> tuned_fault_processor_config(const Tuned& tuned, T sample_time) {
  return detail::accepted_by<FaultProcessor<T>>(fault_processor_config(Airframe<T>::from(tuned.airframe), sample_time));
}

template <class T, class Tuned>
std::optional<FaultProcessorConfig<T>> tuned_fault_processor_config(const Tuned& tuned) {
  return tuned_fault_processor_config<T>(tuned, T(tuned.sample_time));
}

}  // namespace ladrc::control

#pragma once
// The one path from the controller's nominal model of the aircraft (control::Airframe) to
// the configurations of the runtime's blocks: the LADRC cascade, the PID baseline and the
// fault processor. The simulator (objectives/controller_setup.cpp,
// simulation/prepared_scenario.cpp), a generated gains.hpp (control/tuned_cascade.hpp) and
// the tests all build them here, so a flight in the tuner and on the target share limits,
// hover thrust and the processor's model.
//
// Header-only, standard library only, no allocation, no exceptions: the blocks' configure()
// is where a configuration is refused.

#include <array>

#include "airframe.hpp"
#include "fault_processor.hpp"
#include "ladrc_cascade.hpp"
#include "ladrc_gains.hpp"
#include "loops.hpp"
#include "pid_cascade.hpp"

namespace ladrc::control {

template <class T>
using LadrcGainSet = std::array<LadrcGains<T>, kLoopCount>;  // indexed by loop_index(Loop)
template <class T>
using PidGainSet = std::array<PidGains<T>, kLoopCount>;

// Gains at sample time Ts [s]; limits and the vz loop's hover thrust m g from the airframe.
template <class T>
CascadeConfig<T> ladrc_cascade_config(const Airframe<T>& airframe, const LadrcGainSet<T>& gains, T sample_time,
                                      EsoDiscretisation discretisation = EsoDiscretisation::kZeroOrderHold) {
  CascadeConfig<T> config;
  config.gains = gains;
  config.limits = airframe.limits();
  config.sample_time = sample_time;
  config.hover_thrust = airframe.hover_thrust();
  config.discretisation = discretisation;
  return config;
}

// The paper's PID baseline under the same limits as the LADRC cascade.
template <class T>
PidCascadeConfig<T> pid_cascade_config(const Airframe<T>& airframe, const PidGainSet<T>& gains, T sample_time) {
  PidCascadeConfig<T> config;
  config.gains = gains;
  config.limits = airframe.limits();
  config.sample_time = sample_time;
  config.hover_thrust = airframe.hover_thrust();
  return config;
}

// The time-delay-control fault processor (control/fault_processor.hpp) on the airframe's
// model and mixer, at sample time Ts [s], its deficit filtered with time constant
// filter_tau [s] (FaultProcessorConfig's default unless given).
template <class T>
FaultProcessorConfig<T> fault_processor_config(const Airframe<T>& airframe, T sample_time,
                                               T filter_tau = FaultProcessorConfig<T>{}.filter_tau) {
  FaultProcessorConfig<T> c;
  c.sample_time = sample_time;
  c.mass = airframe.mass;
  c.gravity = airframe.gravity;
  c.inertia_x = airframe.inertia_x;
  c.inertia_y = airframe.inertia_y;
  c.inertia_z = airframe.inertia_z;
  c.mixer = airframe.mixer();
  c.limits = airframe.limits();
  c.filter_tau = filter_tau;
  return c;
}

}  // namespace ladrc::control

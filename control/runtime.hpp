#pragma once
// The whole controller runtime in one include, for builds that want it all: ESO, LADRC law,
// LADRC and PID cascades, mixer and its inverse, fault processor, and the helpers that configure
// them from a generated gains.hpp (tuned_cascade.hpp), and the name tables of their enums
// (enum_names.hpp). Standard library only; included as <ladrc/control/runtime.hpp>.

#include "airframe.hpp"
#include "airframe_config.hpp"
#include "attributes.hpp"
#include "cascade_limits.hpp"
#include "enum_names.hpp"
#include "eso.hpp"
#include "fault_processor.hpp"
#include "ladrc.hpp"
#include "ladrc_cascade.hpp"
#include "ladrc_gains.hpp"
#include "loops.hpp"
#include "measurement.hpp"
#include "mixer.hpp"
#include "pid_cascade.hpp"
#include "scalar_ops.hpp"
#include "sin_cos.hpp"
#include "tilt_to_attitude.hpp"
#include "tuned_cascade.hpp"

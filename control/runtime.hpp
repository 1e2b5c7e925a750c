#pragma once
// The whole controller runtime in one include, for builds that want it all: ESO, LADRC law,
// LADRC and PID cascades, inverse mixer, fault processor, and the helpers that configure
// them from a generated gains.hpp (control/tuned_cascade.hpp), and the name tables of their
// enums (control/enum_names.hpp). Standard library only.

#include "control/airframe.hpp"
#include "control/airframe_config.hpp"
#include "control/cascade_limits.hpp"
#include "control/enum_names.hpp"
#include "control/eso.hpp"
#include "control/fault_processor.hpp"
#include "control/ladrc.hpp"
#include "control/ladrc_cascade.hpp"
#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "control/measurement.hpp"
#include "control/mixer_inverse.hpp"
#include "control/pid_cascade.hpp"
#include "control/sin_cos.hpp"
#include "control/tilt_to_attitude.hpp"
#include "control/tuned_cascade.hpp"

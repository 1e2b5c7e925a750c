#include "plant/quadrotor_params.hpp"

#include <cmath>
#include <sstream>

namespace ladrc::plant {
namespace {

void require_positive(std::vector<std::string>& errors, const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream message;
    message << field << ": must be a positive finite number, got " << value;
    errors.push_back(message.str());
  }
}

}  // namespace

double QuadrotorParams::hover_rotor_speed() const { return std::sqrt(mass * gravity / (4.0 * thrust_coeff)); }

double QuadrotorParams::max_rotor_speed() const {
  return rotor_speed_max > 0.0 ? rotor_speed_max : std::sqrt(2.0) * hover_rotor_speed();
}

control::Airframe<double> QuadrotorParams::airframe() const {
  return {mass,      gravity,   arm_length, thrust_coeff,      torque_coeff,
          inertia_x, inertia_y, inertia_z,  max_rotor_speed(), rotor_speed_min};
}

std::vector<std::string> QuadrotorParams::validate() const {
  std::vector<std::string> errors;
  require_positive(errors, "mass", mass);
  require_positive(errors, "gravity", gravity);
  require_positive(errors, "arm_length", arm_length);
  require_positive(errors, "thrust_coeff", thrust_coeff);
  require_positive(errors, "torque_coeff", torque_coeff);
  require_positive(errors, "inertia_x", inertia_x);
  require_positive(errors, "inertia_y", inertia_y);
  require_positive(errors, "inertia_z", inertia_z);
  require_positive(errors, "sample_time", sample_time);
  if (sample_time > kMaxSampleTime) {
    // A control period longer than a second controls no quadrotor; refusing it here names the
    // key wherever it was set (a job's plant, an airframe file, a gains file's airframe)
    // instead of the flight whose duration it no longer divides into periods.
    std::ostringstream message;
    message << "sample_time: must be at most " << kMaxSampleTime << " s (one control period), got " << sample_time;
    errors.push_back(message.str());
  }
  if (!std::isfinite(rotor_inertia) || rotor_inertia < 0.0) {
    std::ostringstream message;
    message << "rotor_inertia: must be a non-negative finite number, got " << rotor_inertia;
    errors.push_back(message.str());
  }
  if (!std::isfinite(rotor_speed_max) || rotor_speed_max < 0.0) {
    std::ostringstream message;
    message << "rotor_speed_max: must be 0 (default: twice hover thrust) or positive, got " << rotor_speed_max;
    errors.push_back(message.str());
  } else if (errors.empty() && max_rotor_speed() <= hover_rotor_speed()) {
    std::ostringstream message;
    message << "rotor_speed_max: must exceed the hover speed " << hover_rotor_speed()
            << " rad/s or the aircraft cannot hold altitude, got " << rotor_speed_max;
    errors.push_back(message.str());
  }
  const auto require_non_negative = [&errors](const char* field, double value, const char* zero_means) {
    if (!std::isfinite(value) || value < 0.0) {
      std::ostringstream message;
      message << field << ": must be 0 (" << zero_means << ") or a positive finite number, got " << value;
      errors.push_back(message.str());
    }
  };
  require_non_negative("motor_time_constant", motor_time_constant, "rotors follow their command at once");
  require_non_negative("rotor_accel_max", rotor_accel_max, "no limit");
  require_non_negative("rotor_speed_min", rotor_speed_min, "no idle speed");
  if (rotor_accel_max > 0.0 && !(motor_time_constant > 0.0)) {
    std::ostringstream message;
    message << "rotor_accel_max: limits a lagging rotor's acceleration, so it needs motor_time_constant > 0, got "
            << rotor_accel_max << " with motor_time_constant " << motor_time_constant;
    errors.push_back(message.str());
  }
  // The rotor lag is integrated by the plant's explicit RK4 steps, which multiply the gap to
  // the command by R(h/tau) = 1 - z + z^2/2 - z^3/6 + z^4/24 per step: beyond z = 2.785 the
  // rotors run away from their commands, and well before it they lag far more than tau says.
  // Up to z = 1 it is within z^5/120 < 1 % of the gap of e^-z (the bound
  // tests/quadrotor_plant_test.cpp holds the step response to).
  if (errors.empty() && substeps >= 1 && motor_time_constant > 0.0 && sample_time / substeps > motor_time_constant) {
    const double needed = std::ceil(sample_time / motor_time_constant);
    std::ostringstream message;
    message << "motor_time_constant: must be at least the RK4 step sample_time/substeps = " << sample_time / substeps
            << " s, which cannot integrate a faster motor (the rotors would run away from their commands): ";
    if (needed <= 1000.0)
      message << "set substeps " << static_cast<int>(needed) << " or more";
    else
      message << "substeps (at most 1000) cannot, so at least sample_time/1000 = " << sample_time / 1000.0 << " s";
    message << ", got " << motor_time_constant;
    errors.push_back(message.str());
  }
  if (errors.empty() && rotor_speed_min >= hover_rotor_speed()) {
    std::ostringstream message;
    message << "rotor_speed_min: must be below the hover speed " << hover_rotor_speed()
            << " rad/s or the aircraft cannot descend, got " << rotor_speed_min;
    errors.push_back(message.str());
  }
  if (measurement_delay < 0 || measurement_delay > kMaxMeasurementDelay) {
    std::ostringstream message;
    message << "measurement_delay: must be an integer in [0, " << kMaxMeasurementDelay << "] control periods, got "
            << measurement_delay;
    errors.push_back(message.str());
  }
  if (substeps < 1 || substeps > 1000) {
    std::ostringstream message;
    message << "substeps: must be an integer in [1, 1000], got " << substeps;
    errors.push_back(message.str());
  }
  return errors;
}

std::vector<std::string> PlantVariation::validate() const {
  std::vector<std::string> errors;
  require_positive(errors, "mass_scale", mass_scale);
  require_positive(errors, "inertia_scale", inertia_scale);
  return errors;
}

}  // namespace ladrc::plant

#pragma once
// Output limits of the nine cascade loops, shared by the LADRC cascade and the PID baseline
// so that the two are compared under the same actuator and envelope limits.

#include <cmath>
#include <limits>

namespace ladrc::control {

template <class T>
struct CascadeLimits {
  // Position loops' output, |v_ref| [m/s]. The paper's ellipse (4.1) needs 6 m/s.
  T horizontal_speed_max = T(8);
  T vertical_speed_max = T(3);
  // Velocity loops' output, |u_x|, |u_y| [rad]: keeps the small-angle inverse of the
  // translational dynamics (DESIGN.md section 3) meaningful.
  T tilt_max = T(0.5);
  // Actuator limits: no sensible default without the airframe, so they start as NaN and a
  // cascade refuses to configure until they are set (see from_airframe).
  T thrust_max = std::numeric_limits<T>::quiet_NaN();        // U1 in [0, thrust_max] [N]
  T roll_torque_max = std::numeric_limits<T>::quiet_NaN();   // |U2| [N m]
  T pitch_torque_max = std::numeric_limits<T>::quiet_NaN();  // |U3| [N m]
  T yaw_torque_max = std::numeric_limits<T>::quiet_NaN();    // |U4| [N m]

  // The largest commands the mixer (DESIGN.md section 2) can produce with every rotor in
  // [0, w_max]: U1 = 4 b w_max^2; U2, U3 = 2 b l w_max^2 (two rotors full, two off);
  // U4 = 2 d w_max^2. b = C_T [N s^2], d = C_M [N m s^2], l [m], w_max [rad/s]. Mass m [kg]
  // and gravity g [m/s^2] are accepted so that callers pass the airframe in one go; the
  // envelope limits keep their defaults.
  static CascadeLimits from_airframe([[maybe_unused]] T m, [[maybe_unused]] T g, T b, T d, T l, T w_max) {
    CascadeLimits limits;
    const T w2 = w_max * w_max;
    limits.thrust_max = T(4) * b * w2;
    limits.roll_torque_max = T(2) * b * l * w2;
    limits.pitch_torque_max = limits.roll_torque_max;
    limits.yaw_torque_max = T(2) * d * w2;
    return limits;
  }

  // True when every limit is finite and > 0.
  bool valid() const {
    for (const T v : {horizontal_speed_max, vertical_speed_max, tilt_max, thrust_max, roll_torque_max, pitch_torque_max,
                      yaw_torque_max}) {
      if (!(std::isfinite(v) && v > T(0))) return false;
    }
    return true;
  }
};

}  // namespace ladrc::control

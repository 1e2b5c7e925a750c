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
  // cascade refuses to configure until they are set (control::Airframe::limits()).
  T thrust_max = std::numeric_limits<T>::quiet_NaN();        // U1 in [0, thrust_max] [N]
  T roll_torque_max = std::numeric_limits<T>::quiet_NaN();   // |U2| [N m]
  T pitch_torque_max = std::numeric_limits<T>::quiet_NaN();  // |U3| [N m]
  T yaw_torque_max = std::numeric_limits<T>::quiet_NaN();    // |U4| [N m]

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

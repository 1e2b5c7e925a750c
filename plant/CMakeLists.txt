# The quadrotor model of DESIGN.md section 2. ladrc::control for control/sin_cos.hpp (the
# plant takes its sines from the runtime's kernel so that plant and controllers share one set
# of rounding) and control/airframe.hpp (the nominal model the controllers are built from).
ladrc_library(plant
  SOURCES
  quadrotor_params.cpp
  disturbance.cpp
  rotor_faults.cpp
  quadrotor_plant.cpp
  LINKS Eigen3::Eigen ladrc::control)

add_library(ladrc_plant
  quadrotor_params.cpp
  disturbance.cpp
  rotor_faults.cpp
  quadrotor_plant.cpp)
add_library(ladrc::plant ALIAS ladrc_plant)
target_include_directories(ladrc_plant PUBLIC ${PROJECT_SOURCE_DIR})
# ladrc::control for control/sin_cos.hpp only: the plant takes its sines from the runtime's
# kernel so that plant and controllers share one set of rounding.
target_link_libraries(ladrc_plant PUBLIC Eigen3::Eigen ladrc::control)
ladrc_target_defaults(ladrc_plant)

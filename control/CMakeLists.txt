# The controller runtime: header-only, standard library only, templated on the scalar, so
# that flight firmware can compile the very code the simulator tunes.
add_library(ladrc_control INTERFACE)
add_library(ladrc::control ALIAS ladrc_control)
target_include_directories(ladrc_control INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(ladrc_control INTERFACE cxx_std_20)

# The controller runtime: header-only, standard library only, templated on the scalar, so
# that flight firmware can compile the very code the simulator tunes.
add_library(ladrc_control INTERFACE)
add_library(ladrc::control ALIAS ladrc_control)
# The installed package calls it ladrc::runtime (cmake/LadrcInstall.cmake); the alias lets an
# in-tree consumer use the same name.
add_library(ladrc::runtime ALIAS ladrc_control)
set_target_properties(ladrc_control PROPERTIES EXPORT_NAME runtime)
include(GNUInstallDirs)
# Headers include each other as "control/<name>.hpp": in the tree the root is the source
# directory; installed, the headers sit in <prefix>/include/ladrc/control/, so the root is
# <prefix>/include/ladrc (a generic "control/" folder never lands in <prefix>/include).
target_include_directories(ladrc_control INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ladrc>)
# C++17 is enough for these headers (the consumer example builds them as C++17), and many
# embedded toolchains stop there; the project itself compiles them as C++20.
target_compile_features(ladrc_control INTERFACE cxx_std_17)

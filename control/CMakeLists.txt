# The controller runtime: header-only, standard library only, templated on the scalar, so
# that flight firmware can compile the very code the simulator tunes.
#
# One name throughout: the folder control/, the namespace ladrc::control, the target
# ladrc::control, the headers <ladrc/control/NAME.hpp>. A firmware includes them with its
# include root (-I PREFIX/include), so they never clash with a control/ folder of its own;
# inside the runtime the headers include each other by file name alone, which resolves
# beside the including header wherever the folder lands.
add_library(ladrc_control INTERFACE)
add_library(ladrc::control ALIAS ladrc_control)
set_target_properties(ladrc_control PROPERTIES EXPORT_NAME control)
include(GNUInstallDirs)
# In the tree, <ladrc/control/...> resolves through a link in the build tree, so that an
# add_subdirectory consumer writes the same includes as one of the installed package; the
# project's own folders include "control/..." from the source root.
set(LADRC_CONTROL_INCLUDE_ROOT ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${LADRC_CONTROL_INCLUDE_ROOT}/ladrc)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${LADRC_CONTROL_INCLUDE_ROOT}/ladrc/control SYMBOLIC)
target_include_directories(ladrc_control INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${LADRC_CONTROL_INCLUDE_ROOT}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# C++17 is enough for these headers (the consumer example builds them as C++17), and many
# embedded toolchains stop there; the project itself compiles them as C++20.
target_compile_features(ladrc_control INTERFACE cxx_std_17)

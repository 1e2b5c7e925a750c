# The pagmo2 peer optimisers (pagmo:pso, pagmo:pso_gen, pagmo:cmaes, pagmo:sade,
# pagmo:de1220), in two parts (pagmo_module.hpp):
#   ladrc::optimizer_pagmo  static, linked by the app (compare, optimize) and the tests: the
#                           names and options, and minimize_pagmo, which dlopens
#   ladrc_pagmo_peers       the module ladrc-tune-pagmo.so: the adapter, the only code that
#                           links libpagmo, whose load costs every process ~55 ms.
# ladrc::optimizer never depends on either; both are built only when CMake found pagmo2.

# The module's place relative to the tool's directory: the install layout's, which the build
# tree copies (bin/ and lib/ladrc-tune/ under the build directory), so that one relative path
# finds it from build/bin/ladrc-tune, from the tests beside it and from an installed tool.
include(GNUInstallDirs)
set(LADRC_PAGMO_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/ladrc-tune PARENT_SCOPE)  # cmake/LadrcInstall.cmake
file(RELATIVE_PATH pagmo_module_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/ladrc-tune)
set(pagmo_module_file ladrc-tune-pagmo${CMAKE_SHARED_MODULE_SUFFIX})
cmake_path(ABSOLUTE_PATH pagmo_module_dir BASE_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} NORMALIZE
           OUTPUT_VARIABLE pagmo_module_build_dir)
set(pagmo_module_definitions LADRC_PAGMO_MODULE_PATH="${pagmo_module_dir}/${pagmo_module_file}"
                             LADRC_PAGMO_MODULE_BUILD="${PROJECT_VERSION}")

add_library(ladrc_optimizer_pagmo STATIC pagmo_options.cpp pagmo_loader.cpp)
add_library(ladrc::optimizer_pagmo ALIAS ladrc_optimizer_pagmo)
target_link_libraries(ladrc_optimizer_pagmo PUBLIC ladrc::optimizer PRIVATE ${CMAKE_DL_LIBS})
# Whoever links the adapter may use it: the app's dispatch and the tests test for this (and
# the tests find the module as the loader does, through pagmo_module.hpp).
target_compile_definitions(ladrc_optimizer_pagmo PUBLIC LADRC_HAVE_PAGMO=1 ${pagmo_module_definitions})
ladrc_target_defaults(ladrc_optimizer_pagmo)
# Built with the tool, so that a build of ladrc-tune always has the module it loads.
add_dependencies(ladrc_optimizer_pagmo ladrc_pagmo_peers)

# Links its own copy of the ladrc::optimizer objects it uses (CountedObjective, RunRecorder,
# RandomStream; stateless), so that library is position-independent; none of their symbols
# is exported, only the entry point.
set_target_properties(ladrc_optimizer PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(ladrc_pagmo_peers MODULE pagmo_adapter.cpp)
target_link_libraries(ladrc_pagmo_peers PRIVATE ladrc::optimizer Pagmo::pagmo)
target_compile_definitions(ladrc_pagmo_peers PRIVATE ${pagmo_module_definitions})
target_link_options(ladrc_pagmo_peers PRIVATE LINKER:--exclude-libs,ALL)
if(NOT LADRC_SANITIZE)
  # Every symbol resolved when it is linked, not when a user first names a peer (a sanitizer
  # runtime is linked into executables only, so its symbols stay undefined in the module).
  target_link_options(ladrc_pagmo_peers PRIVATE LINKER:--no-undefined)
endif()
set_target_properties(ladrc_pagmo_peers PROPERTIES
  PREFIX ""
  OUTPUT_NAME ladrc-tune-pagmo
  LIBRARY_OUTPUT_DIRECTORY ${pagmo_module_build_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
ladrc_target_defaults(ladrc_pagmo_peers)

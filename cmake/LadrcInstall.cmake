# Install rules and the CMake package `ladrc`: after `cmake --install <build> --prefix P`,
# another project does
#   find_package(ladrc CONFIG REQUIRED)            # with -DCMAKE_PREFIX_PATH=P
#   target_link_libraries(app PRIVATE ladrc::control)
# and compiles the controller runtime (#include <ladrc/control/NAME.hpp>, standard library
# only) against the gains.hpp a tune run wrote (docs/integration.md).
#
# Installed:
#   P/include/ladrc/control/*.hpp          the runtime headers (include root P/include)
#   P/share/ladrc/cmake/ladrc*.cmake       package config, version and exported targets
#   P/bin/ladrc-tune                       the tuner, so the prefix can regenerate gains.hpp
#   P/lib/ladrc-tune/ladrc-tune-pagmo.so   its pagmo2 peers, loaded when one is named (with pagmo2)
#   P/share/doc/ladrc-tune/integration.md      how to consume it
# The package is architecture independent (header-only runtime): it lives under share/, and
# its version file does not check the consumer's pointer size.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(LADRC_INSTALL_TOOL "Install the ladrc-tune executable with the runtime package" ON)

set(LADRC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_DATADIR}/ladrc/cmake
    CACHE STRING "Where the ladrc package config goes, relative to the prefix")

install(TARGETS ladrc_control EXPORT ladrcTargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/control/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ladrc/control
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT ladrcTargets NAMESPACE ladrc:: DESTINATION ${LADRC_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ladrcConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ladrcConfig.cmake
                              INSTALL_DESTINATION ${LADRC_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the runtime's API, so only the same minor version matches.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ladrcConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ladrcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ladrcConfigVersion.cmake
        DESTINATION ${LADRC_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/integration.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(LADRC_INSTALL_TOOL)
  install(TARGETS ladrc-tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET ladrc_pagmo_peers)
    # Where the tool looks for it: the same place relative to bin/ (optimizer/pagmo/).
    install(TARGETS ladrc_pagmo_peers LIBRARY DESTINATION ${LADRC_PAGMO_MODULE_INSTALL_DIR})
  endif()
endif()

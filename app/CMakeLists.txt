configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.hpp @ONLY)

file(GLOB LADRC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LADRC_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# The MPI side of `tune` (mpi_*.cpp) replaces the single-process stub when MPI is there.
list(FILTER LADRC_APP_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
if(LADRC_HAVE_MPI)
  list(REMOVE_ITEM LADRC_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tune_cluster_local.cpp)
  file(GLOB LADRC_APP_MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi_*.cpp)
  list(APPEND LADRC_APP_SOURCES ${LADRC_APP_MPI_SOURCES})
endif()
add_library(ladrc_app_lib STATIC ${LADRC_APP_SOURCES})
add_library(ladrc::app_lib ALIAS ladrc_app_lib)
target_include_directories(ladrc_app_lib PUBLIC ${PROJECT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(ladrc_app_lib PUBLIC LADRC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ladrc_app_lib PUBLIC ladrc::objectives ladrc::optimizer ladrc::plant
                                           ladrc::control nlohmann_json::nlohmann_json CLI11::CLI11)
if(LADRC_HAVE_MPI)
  target_link_libraries(ladrc_app_lib PUBLIC ladrc::distributed)
endif()
if(TARGET ladrc::optimizer_pagmo)
  # compare/optimize offer the pagmo: peers (app/bench_optimizers.cpp).
  target_link_libraries(ladrc_app_lib PUBLIC ladrc::optimizer_pagmo)
endif()
ladrc_target_defaults(ladrc_app_lib)

add_executable(ladrc-tune main.cpp)
target_link_libraries(ladrc-tune PRIVATE ladrc::app_lib)
ladrc_target_defaults(ladrc-tune)

include(${PROJECT_SOURCE_DIR}/cmake/LadrcEmbed.cmake)
ladrc_embed_text(ladrc_app_lib hand_picked_gains ${PROJECT_SOURCE_DIR}/configs/gains/hand_picked.json)
# The default job and the scenarios it names, so `ladrc-tune tune` runs from anywhere.
ladrc_embed_files(ladrc_app_lib config_files ${PROJECT_SOURCE_DIR}/configs
                  ${PROJECT_SOURCE_DIR}/configs/paper.json ${PROJECT_SOURCE_DIR}/configs/scenarios/*.json)

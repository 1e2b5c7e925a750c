# The project's one parallel loop (parallel_for.hpp): header-only, OpenMP. The bottom layer,
# below optimizer/ as below the quadrotor folders, so that every folder may use it
# (cmake/LadrcLayering.cmake); it depends on nothing of the project.
add_library(ladrc_parallel INTERFACE)
add_library(ladrc::parallel ALIAS ladrc_parallel)
target_include_directories(ladrc_parallel INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ladrc_parallel INTERFACE OpenMP::OpenMP_CXX)

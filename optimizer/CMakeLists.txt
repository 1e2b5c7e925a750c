# Generic box-bounded minimisers over a batch objective; knows nothing of quadrotors (no
# dependency on plant/, control/, objectives/ or app/, and no JSON).
file(GLOB LADRC_OPTIMIZER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ladrc_optimizer STATIC ${LADRC_OPTIMIZER_SOURCES})
add_library(ladrc::optimizer ALIAS ladrc_optimizer)
set_target_properties(ladrc_optimizer PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(ladrc_optimizer PUBLIC ${PROJECT_SOURCE_DIR})
# NLopt through its C API (<nlopt.h>): the callback boundary is explicit, which is where
# exceptions must be stopped.
target_link_libraries(ladrc_optimizer PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX NLopt::nlopt)
ladrc_target_defaults(ladrc_optimizer)

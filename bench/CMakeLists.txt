file(GLOB LADRC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(LADRC_BENCH_SOURCES)
  add_executable(ladrc_bench ${LADRC_BENCH_SOURCES})
  target_link_libraries(ladrc_bench PRIVATE ladrc::app_lib ladrc::objectives ladrc::plant ladrc::control
                                            ladrc::optimizer benchmark::benchmark_main)
  ladrc_target_defaults(ladrc_bench)
endif()

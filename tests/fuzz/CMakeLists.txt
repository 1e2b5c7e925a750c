# libFuzzer targets for the parsers of user input (docs/hardening.md); added by
# cmake/LadrcSanitizers.cmake when LADRC_FUZZ is on. scripts/sanitize.sh runs them.
foreach(parser job scenario gains)
  add_executable(fuzz_${parser} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${parser}.cpp)
  target_link_libraries(fuzz_${parser} PRIVATE ladrc::config ladrc::tuning)
  target_compile_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
  ladrc_target_defaults(fuzz_${parser})
endforeach()

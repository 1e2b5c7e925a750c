# Sanitizer and fuzzer builds (docs/hardening.md).
#
#   -DLADRC_SANITIZE=address,undefined   instrument the project's own targets (libraries, the
#                                        CLI, the tests); third-party code stays as installed
#   -DLADRC_FUZZ=ON                      build the libFuzzer targets of tests/fuzz (clang only);
#                                        with LADRC_SANITIZE and the tests in the same build, one
#                                        clang build serves both (scripts/sanitize.sh)
#
# Included at the end of the top-level CMakeLists.txt, after every project target exists:
# the flags are added target by target, so imported targets (GTest, NLopt, ...) are never
# touched and a sanitizer run reports only what our code does.

set(LADRC_SANITIZE "" CACHE STRING "Comma-separated sanitizers for project targets, e.g. address,undefined")
option(LADRC_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
set(LADRC_SANITIZE_OPT -O2 CACHE STRING "Optimisation of the libraries and the CLI in a sanitizer build")
set(LADRC_SANITIZE_TEST_OPT -O1 CACHE STRING "Optimisation of the test and fuzz sources in a sanitizer build")

# Every target defined in `dir` and below, in definition order.
function(ladrc_collect_targets dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    ladrc_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

set(_ladrc_instrument_flags "")
if(LADRC_SANITIZE)
  string(REPLACE "," ";" _ladrc_sanitizers "${LADRC_SANITIZE}")
  foreach(s IN LISTS _ladrc_sanitizers)
    if(NOT s MATCHES "^(address|undefined|leak)$")
      # thread/memory need an instrumented libgomp and libstdc++; refuse rather than report noise.
      message(FATAL_ERROR "LADRC_SANITIZE: unsupported sanitizer '${s}' (use address, undefined, leak)")
    endif()
  endforeach()
  # -fno-sanitize-recover: a UBSan finding must fail the test that triggers it, not scroll by.
  # Frame pointers and line tables keep the reports readable when optimised.
  list(APPEND _ladrc_instrument_flags -fsanitize=${LADRC_SANITIZE} -fno-sanitize-recover=all
       -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    list(APPEND _ladrc_instrument_flags -gline-tables-only)
  else()
    # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> once ASan is on
    # (std::function moves in regex_automaton.h); with warnings as errors that stops the
    # build, so it is off for the sanitizer build only.
    list(APPEND _ladrc_instrument_flags -g1 -Wno-maybe-uninitialized)
  endif()
endif()

if(LADRC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LADRC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT LADRC_SANITIZE)
    # The sanitizer runtime both finds the bugs and defines the coverage callbacks that the
    # instrumented config library calls from every executable linking it.
    message(FATAL_ERROR "LADRC_FUZZ needs LADRC_SANITIZE (e.g. -DLADRC_SANITIZE=address,undefined)")
  endif()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
endif()

if(_ladrc_instrument_flags)
  ladrc_collect_targets("${PROJECT_SOURCE_DIR}" _ladrc_targets)
  foreach(t IN LISTS _ladrc_targets)
    get_target_property(kind ${t} TYPE)
    if(kind MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      # Optimisation of an instrumented build (measured in docs/hardening.md): the libraries
      # and the CLI at LADRC_SANITIZE_OPT, since the suite's tune and simulate runs spend their
      # time in the rollout loops; the test and fuzz sources at LADRC_SANITIZE_TEST_OPT. Target
      # options follow CMAKE_CXX_FLAGS_<CONFIG> on the command line, so they win over -O3.
      if(t MATCHES "^(ladrc_tests|fuzz_.*)$")
        set(opt ${LADRC_SANITIZE_TEST_OPT})
      else()
        set(opt ${LADRC_SANITIZE_OPT})
      endif()
      target_compile_options(${t} PRIVATE ${opt} ${_ladrc_instrument_flags})
      target_link_options(${t} PRIVATE ${_ladrc_instrument_flags})
    endif()
  endforeach()
  message(STATUS "ladrc: instrumenting project targets with ${_ladrc_instrument_flags} (${LADRC_SANITIZE_OPT}; tests and fuzzers ${LADRC_SANITIZE_TEST_OPT})")
endif()

if(LADRC_FUZZ)
  # Coverage feedback only where the parsers live (config: job, scenario and gains loaders); the
  # fuzz executables add -fsanitize=fuzzer themselves (tests/fuzz/CMakeLists.txt), which
  # brings libFuzzer's main. The rollout libraries stay without it: the test suite, built in
  # the same folder, spends its time in their loops, and trace-pc/trace-cmp callbacks there
  # would cost a call per comparison of the hot loop for feedback the parsers do not need.
  # cmake/fuzz_coverage_ignorelist.txt keeps the flight code's inline copies in config's objects
  # uninstrumented, since the linker may choose those copies for the executables.
  target_compile_options(ladrc_config PRIVATE -fsanitize=fuzzer-no-link
                         -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/cmake/fuzz_coverage_ignorelist.txt)
endif()

if(LADRC_SANITIZE AND TARGET ladrc_tests)
  # The CLI tune tests tune a smaller budget under the sanitizers (tests/cli_tune_test.cpp).
  target_compile_definitions(ladrc_tests PRIVATE LADRC_TESTS_SANITIZED)
endif()

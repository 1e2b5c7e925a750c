# Sanitizer and fuzzer builds (docs/hardening.md).
#
#   -DLADRC_SANITIZE=address,undefined   instrument the project's own targets (libraries, the
#                                        CLI, the tests); third-party code stays as installed
#   -DLADRC_FUZZ=ON                      build the libFuzzer targets of tests/fuzz (clang only)
#
# Included at the end of the top-level CMakeLists.txt, after every project target exists:
# the flags are added target by target, so imported targets (GTest, NLopt, ...) are never
# touched and a sanitizer run reports only what our code does.

set(LADRC_SANITIZE "" CACHE STRING "Comma-separated sanitizers for project targets, e.g. address,undefined")
option(LADRC_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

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
  # Frame pointers and line tables keep the reports readable at -O2.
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
  # Coverage feedback for the libraries the parsers live in; the fuzz executables add
  # -fsanitize=fuzzer themselves (tests/fuzz/CMakeLists.txt), which brings libFuzzer's main.
  list(APPEND _ladrc_instrument_flags -fsanitize=fuzzer-no-link)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
endif()

if(_ladrc_instrument_flags)
  ladrc_collect_targets("${PROJECT_SOURCE_DIR}" _ladrc_targets)
  foreach(t IN LISTS _ladrc_targets)
    get_target_property(kind ${t} TYPE)
    if(kind MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_compile_options(${t} PRIVATE ${_ladrc_instrument_flags})
      target_link_options(${t} PRIVATE ${_ladrc_instrument_flags})
    endif()
  endforeach()
  message(STATUS "ladrc: instrumenting project targets with ${_ladrc_instrument_flags}")
endif()

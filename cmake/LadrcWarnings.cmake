# One place for the flags every project target gets, so that third-party code is never
# held to them.
function(ladrc_target_defaults target)
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports std::string concatenation as overlapping memcpy (GCC bug 105329).
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(LADRC_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(LADRC_NATIVE)
    # No fused multiply-add contraction: GCC contracts a*b+c where the machine has FMA, and
    # where it does so differs between the scalar and the lane (vectorised) form of the same
    # formula, which must give the same bits (simulation/batched_rollout.hpp).
    target_compile_options(${target} PRIVATE -march=native -ffp-contract=off)
  endif()
endfunction()

# One folder's library: ladrc_<name> (alias ladrc::<name>) from the sources listed, with the
# project root as include root and the links given as its public dependencies.
#   ladrc_library(simulation SOURCES a.cpp b.cpp LINKS ladrc::plant ladrc::control)
function(ladrc_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINKS")
  add_library(ladrc_${name} STATIC ${arg_SOURCES})
  add_library(ladrc::${name} ALIAS ladrc_${name})
  target_include_directories(ladrc_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ladrc_${name} PUBLIC ${arg_LINKS})
  ladrc_target_defaults(ladrc_${name})
endfunction()

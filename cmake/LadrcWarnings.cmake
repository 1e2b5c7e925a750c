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
    # formula, which must give the same bits (objectives/batched_rollout.hpp).
    target_compile_options(${target} PRIVATE -march=native -ffp-contract=off)
  endif()
endfunction()

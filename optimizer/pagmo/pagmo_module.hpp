#pragma once
// The seam between ladrc-tune and its pagmo peers' module (ladrc-tune-pagmo.so).
//
// Why a module: libpagmo's static initialisers copy its CEC 2013/2014 test-suite tables
// (about 16 MB of constants in its .rodata) into heap vectors when the library is loaded,
// ~55 ms of page faults and memcpy before main(), whether or not a pagmo peer is used
// (docs/hardening.md). So the code that includes pagmo (pagmo_adapter.cpp) is a shared
// module that only minimize_pagmo() dlopens, the first time a pagmo: name is checked or run;
// names and options are parsed without it (pagmo_options.cpp).
//
// Where: the module is installed beside the tool, at kPagmoModulePath relative to the
// directory of the running executable (/proc/self/exe): bin/../lib/ladrc-tune/ in an install
// and in the build tree alike (optimizer/pagmo/CMakeLists.txt puts it there in both).
//
// The module exports one C symbol, kPagmoModuleSymbol, returning its PagmoModule. The loader
// refuses a module whose `abi` or `build` differ from its own: the function pointer passes
// C++ types, so both sides must be built from the same sources by the same compiler.

#include <cstdint>
#include <string>

#include "optimizer/pagmo/pagmo_adapter.hpp"

namespace ladrc::optimizer {

// Bump when PagmoModule, PagmoOptions, Problem, StoppingCriteria or Summary change layout.
inline constexpr int kPagmoModuleAbi = 1;

// What both sides were built as: the project version (LADRC_PAGMO_MODULE_BUILD, from CMake)
// and the compiler.
inline constexpr const char* kPagmoModuleBuild = LADRC_PAGMO_MODULE_BUILD " / " __VERSION__;

// The module's path relative to the executable's directory (from CMake's install layout).
inline constexpr const char* kPagmoModulePath = LADRC_PAGMO_MODULE_PATH;

inline constexpr const char* kPagmoModuleSymbol = "ladrc_pagmo_module";

struct PagmoModule {
  int abi;            // kPagmoModuleAbi of the module's build
  const char* build;  // kPagmoModuleBuild of the module's build
  // minimize_pagmo's body: options and stop already validated by the caller.
  Summary (*minimize)(const Problem& problem, const PagmoOptions& options, const StoppingCriteria& stop,
                      std::uint64_t seed);
};

using PagmoModuleEntry = const PagmoModule* (*)();

}  // namespace ladrc::optimizer

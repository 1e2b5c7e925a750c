// minimize_pagmo() in the tool: loads the pagmo peers' module once, on first use, and calls
// into it (pagmo_module.hpp says why and where it is).
#include "optimizer/pagmo/pagmo_adapter.hpp"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "optimizer/pagmo/pagmo_module.hpp"

namespace ladrc::optimizer {
namespace {

struct LoadedModule {
  const PagmoModule* module = nullptr;  // null when loading failed
  std::string error;                    // why, naming the path
};

LoadedModule load_module() {
  LoadedModule loaded;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    loaded.error = "cannot find the running executable to look beside it for the pagmo module (" + ec.message() + ")";
    return loaded;
  }
  const std::string path = (exe.parent_path() / kPagmoModulePath).lexically_normal().string();
  const auto fail = [&](const std::string& why) {
    loaded.error = "the pagmo peers' module " + path + " " + why + " (ladrc-tune loads them from <bin>/" +
                   kPagmoModulePath + ", built and installed with it)";
  };
  // Never closed: pagmo's and TBB's static objects live until the process exits.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    std::string why = error ? error : "unknown dlopen error";
    if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);  // named once is enough
    fail("cannot be loaded: " + why);
    return loaded;
  }
  void* entry = dlsym(handle, kPagmoModuleSymbol);
  if (entry == nullptr) {
    fail(std::string("has no entry point ") + kPagmoModuleSymbol);
    return loaded;
  }
  const PagmoModule* module = reinterpret_cast<PagmoModuleEntry>(entry)();
  if (module == nullptr || module->abi != kPagmoModuleAbi || module->build == nullptr ||
      std::strcmp(module->build, kPagmoModuleBuild) != 0 || module->minimize == nullptr) {
    fail(std::string("was built for another ladrc-tune (module: ") + (module && module->build ? module->build : "?") +
         ", abi " + std::to_string(module ? module->abi : 0) + "; tool: " + kPagmoModuleBuild + ", abi " +
         std::to_string(kPagmoModuleAbi) + ")");
    return loaded;
  }
  loaded.module = module;
  return loaded;
}

const LoadedModule& loaded_module() {
  static const LoadedModule loaded = load_module();  // once, thread-safe
  return loaded;
}

}  // namespace

std::string pagmo_module_error() { return loaded_module().error; }

Summary minimize_pagmo(const Problem& problem, const PagmoOptions& options, const StoppingCriteria& stop,
                       std::uint64_t seed) {
  OptionIssues issues;
  append_prefixed(issues, options.validate(), "pagmo");
  append_prefixed(issues, stop.validate(), "stop");
  if (!issues.empty()) throw std::invalid_argument(options.canonical_name() + ": invalid options: " + join(issues));
  const LoadedModule& loaded = loaded_module();
  if (loaded.module == nullptr) throw std::runtime_error(options.canonical_name() + ": " + loaded.error);
  return loaded.module->minimize(problem, options, stop, seed);
}

}  // namespace ladrc::optimizer

#include "compare/bench_optimizers.hpp"

#include <stdexcept>

#ifdef LADRC_HAVE_PAGMO
#include "optimizer/pagmo/pagmo_adapter.hpp"
#endif

namespace ladrc::compare {
namespace {

bool is_pagmo_name(const std::string& name) { return name.rfind("pagmo:", 0) == 0; }

#ifdef LADRC_HAVE_PAGMO
// pagmo's population is the swarm size option, so --swarm-size and a job's swarm_size set
// it for every population-based method alike.
optimizer::PagmoOptions pagmo_options(const optimizer::OptimizerOptions& o, std::string& error, bool& ok) {
  optimizer::PagmoOptions p;
  p.population = o.pso.swarm_size;
  ok = optimizer::parse_pagmo_spec(o.name, p, error);
  return p;
}
#endif

}  // namespace

bool have_pagmo() {
#ifdef LADRC_HAVE_PAGMO
  return true;
#else
  return false;
#endif
}

std::vector<std::string> bench_optimizer_names() {
  std::vector<std::string> names = optimizer::optimizer_names();
#ifdef LADRC_HAVE_PAGMO
  for (const std::string& n : optimizer::pagmo_algorithm_names()) names.push_back("pagmo:" + n);
#endif
  return names;
}

optimizer::OptionIssues validate_bench_optimizer(const optimizer::OptimizerOptions& options) {
  if (!is_pagmo_name(options.name)) return options.validate();
  optimizer::OptionIssues issues;
  optimizer::append_prefixed(issues, options.stop.validate(), "stop");
#ifdef LADRC_HAVE_PAGMO
  std::string error;
  bool ok = false;
  const optimizer::PagmoOptions p = pagmo_options(options, error, ok);
  if (!ok) {
    issues.push_back({"name", options.name, error});
    return issues;
  }
  for (optimizer::OptionIssue issue : p.validate()) {
    issue.field = issue.field == "population" ? "pso.swarm_size" : "name";
    issues.push_back(std::move(issue));
  }
  // A valid pagmo: name loads the module now, so that a missing one is bad input before any
  // run rather than a failure after the others have run.
  if (issues.empty()) {
    const std::string module_error = optimizer::pagmo_module_error();
    if (!module_error.empty()) issues.push_back({"name", options.name, module_error});
  }
#else
  issues.push_back({"name", options.name,
                    "this build has no pagmo2 (install libpagmo-dev, e.g. with scripts/deps.sh, and reconfigure)"});
#endif
  return issues;
}

optimizer::Summary minimize_bench_optimizer(const optimizer::Problem& problem,
                                            const optimizer::OptimizerOptions& options) {
  if (!is_pagmo_name(options.name)) return optimizer::minimize(problem, options);
  const optimizer::OptionIssues issues = validate_bench_optimizer(options);
  if (!issues.empty()) throw std::invalid_argument("invalid optimiser options: " + optimizer::join(issues));
#ifdef LADRC_HAVE_PAGMO
  std::string error;
  bool ok = false;
  const optimizer::PagmoOptions p = pagmo_options(options, error, ok);
  return optimizer::minimize_pagmo(problem, p, options.stop, options.seed);
#else
  throw std::logic_error("unreachable: pagmo name validated in a build without pagmo2");
#endif
}

}  // namespace ladrc::compare

#include "optimizer/optimizer_registry.hpp"

#include <iterator>
#include <stdexcept>

namespace ladrc::optimizer {
namespace {

// The optimisers known by a plain name; NLopt's are "nlopt:<NAME>[+<LOCAL>]". The list of
// accepted names and the message for an unknown one are both built from it.
constexpr const char* kPlainNames[] = {"pso", "hpso", "sd"};

// The NLopt options with algorithm / local taken from the optimiser name.
bool nlopt_from_name(const OptimizerOptions& options, NloptOptions& out, std::string& error) {
  out = options.nlopt;
  return parse_nlopt_spec(options.name, out, error);
}

}  // namespace

OptionIssues OptimizerOptions::validate() const {
  OptionIssues issues;
  append_prefixed(issues, stop.validate(), "stop");
  if (name == "pso") {
    append_prefixed(issues, pso.validate(), "pso");
  } else if (name == "hpso") {
    const OptionIssues hpso_issues = hpso_options().validate();
    issues.insert(issues.end(), hpso_issues.begin(), hpso_issues.end());
  } else if (name == "sd") {
    append_prefixed(issues, sd.validate(), "sd");
  } else if (is_nlopt_spec(name)) {
    NloptOptions n;
    std::string error;
    if (!nlopt_from_name(*this, n, error)) {
      issues.push_back({"name", name, error});
    } else {
      append_prefixed(issues, n.validate(), "nlopt");
    }
  } else {
    std::string rule = "must be ";
    for (const char* plain : kPlainNames) rule += plain + std::string(", ");
    rule.resize(rule.size() - 2);
    issues.push_back({"name", name, rule + " or nlopt:<NAME>[+<LOCAL>]"});
  }
  return issues;
}

std::vector<std::string> optimizer_names() {
  std::vector<std::string> out(std::begin(kPlainNames), std::end(kPlainNames));
  for (const auto& name : nlopt_algorithm_names()) out.push_back("nlopt:" + name);
  return out;
}

Summary minimize(const Problem& problem, const OptimizerOptions& options) {
  const OptionIssues issues = options.validate();
  if (!issues.empty()) throw std::invalid_argument("invalid optimiser options: " + join(issues));
  if (options.name == "pso") return minimize_pso(problem, options.pso, options.stop, options.seed);
  if (options.name == "hpso") {
    return minimize_hpso(problem, options.hpso_options(), options.stop, options.seed);
  }
  if (options.name == "sd") return minimize_steepest_descent(problem, options.sd, options.stop, options.seed);
  NloptOptions n;
  std::string error;
  nlopt_from_name(options, n, error);  // validated above
  return minimize_nlopt(problem, n, options.stop, options.seed);
}

}  // namespace ladrc::optimizer

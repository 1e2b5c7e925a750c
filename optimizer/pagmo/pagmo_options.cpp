// The pagmo peers' names and options: all of a pagmo: optimiser that needs no pagmo2, so
// that a name is parsed and checked without loading the module (pagmo_module.hpp).
#include "optimizer/pagmo/pagmo_adapter.hpp"

#include <cctype>
#include <limits>

namespace ladrc::optimizer {
namespace {

struct AlgorithmInfo {
  const char* name;
  std::size_t min_population;  // pagmo's own minimum, checked up front for a clear message
};

constexpr AlgorithmInfo kAlgorithms[] = {
    {"pso", 2}, {"pso_gen", 2}, {"cmaes", 5}, {"sade", 7}, {"de1220", 7},
};

const AlgorithmInfo* find_algorithm(std::string_view name) {
  for (const AlgorithmInfo& a : kAlgorithms) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

std::string joined_names() {
  std::string names;
  for (const std::string& n : pagmo_algorithm_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

}  // namespace

OptionIssues PagmoOptions::validate() const {
  OptionIssues issues;
  const AlgorithmInfo* a = find_algorithm(algorithm);
  if (a == nullptr) {
    issues.push_back({"algorithm", algorithm, "must be one of " + joined_names()});
  } else if (population < a->min_population) {
    issues.push_back({"population", issue_value(population),
                      "must be >= " + std::to_string(a->min_population) + " for pagmo's " + algorithm});
  }
  if (population > std::numeric_limits<unsigned>::max()) {
    issues.push_back({"population", issue_value(population), "must fit pagmo's unsigned population size"});
  }
  return issues;
}

bool is_pagmo_spec(std::string_view spec) { return spec.substr(0, 6) == "pagmo:"; }

bool parse_pagmo_spec(std::string_view spec, PagmoOptions& options, std::string& error) {
  if (!is_pagmo_spec(spec)) {
    error = "must start with pagmo:";
    return false;
  }
  std::string name(spec.substr(6));
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (find_algorithm(name) == nullptr) {
    error = "unknown pagmo algorithm \"" + name + "\" (expected one of " + joined_names() + ")";
    return false;
  }
  options.algorithm = name;
  return true;
}

std::vector<std::string> pagmo_algorithm_names() {
  std::vector<std::string> out;
  for (const AlgorithmInfo& a : kAlgorithms) out.emplace_back(a.name);
  return out;
}

}  // namespace ladrc::optimizer

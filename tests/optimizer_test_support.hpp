#pragma once
// Helpers shared by the optimiser tests (optimizer_pso_test.cpp, optimizer_hpso_test.cpp,
// optimizer_registry_test.cpp).

#include <cstddef>

#include "optimizer/stopping.hpp"

namespace ladrc::testing {

// Stops on the evaluation budget alone (no iteration limit), as a comparison at equal budget
// needs.
inline optimizer::StoppingCriteria budget_only(std::size_t budget) {
  optimizer::StoppingCriteria stop;
  stop.iterations = 0;
  stop.budget = budget;
  return stop;
}

}  // namespace ladrc::testing

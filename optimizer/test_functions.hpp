#pragma once
// Standard test functions of any dimension d >= 1 (d >= 2 for Rosenbrock), on their usual
// boxes, with an optional shift.
//
//   sphere      sum z_i^2                                           box [-5.12, 5.12]^d
//   rosenbrock  sum_{i<d-1} 100 (z_{i+1} - z_i^2)^2 + (1 - z_i)^2   box [-5, 10]^d
//   rastrigin   10 d + sum z_i^2 - 10 cos(2 pi z_i)                 box [-5.12, 5.12]^d
//   ackley      -20 exp(-0.2 sqrt(mean z^2)) - exp(mean cos 2 pi z) + 20 + e
//                                                                   box [-32.768, 32.768]^d
//   griewank    1 + sum z_i^2 / 4000 - prod cos(z_i / sqrt(i+1))    box [-600, 600]^d
// All have minimum 0. Unshifted, z = x and the minimiser is 0 (1 for Rosenbrock).
//
// Shifted (shift seed s): an offset o is drawn uniformly from the central half of the box
// ([lo + w/4, hi - w/4] per dimension, w = hi - lo) by the stream (s, 0, i, ProblemShift),
// the minimiser moves to o and z = x - o + x*, where x* is the unshifted minimiser. The box
// is unchanged, so no method wins by sampling the box centre.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "optimizer/batch_evaluator.hpp"
#include "optimizer/enums.hpp"
#include "optimizer/problem.hpp"

namespace ladrc::optimizer {

// Value of `f` at z (already shifted).
double evaluate_test_function(TestFunction f, std::span<const double> z);

class TestProblem {
 public:
  // Throws std::invalid_argument for dim == 0 (or dim < 2 for Rosenbrock).
  TestProblem(TestFunction function, std::size_t dim, std::optional<std::uint64_t> shift_seed = std::nullopt);

  TestFunction function() const { return function_; }
  std::size_t dim() const { return dim_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  // The global minimiser in user coordinates (the minimum value is 0).
  const std::vector<double>& minimizer() const { return minimizer_; }
  std::string name() const;

  // f(x); thread-safe (no state is written).
  double operator()(std::span<const double> x) const;

  // The problem on this function's box, evaluated by `evaluator` (serial if null).
  Problem make_problem(std::shared_ptr<const BatchEvaluator> evaluator = nullptr) const;

 private:
  TestFunction function_;
  std::size_t dim_;
  double lower_, upper_;
  std::vector<double> offset_;     // z = x - offset_
  std::vector<double> minimizer_;  // offset_ + x*
  std::optional<std::uint64_t> shift_seed_;
};

}  // namespace ladrc::optimizer

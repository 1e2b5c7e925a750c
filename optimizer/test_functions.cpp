#include "optimizer/test_functions.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "optimizer/random_stream.hpp"

namespace ladrc::optimizer {

double evaluate_test_function(TestFunction f, std::span<const double> z) {
  const std::size_t d = z.size();
  constexpr double two_pi = 2.0 * std::numbers::pi;
  switch (f) {
    case TestFunction::kSphere: {
      double s = 0.0;
      for (double v : z) s += v * v;
      return s;
    }
    case TestFunction::kRosenbrock: {
      double s = 0.0;
      for (std::size_t i = 0; i + 1 < d; ++i) {
        const double a = z[i + 1] - z[i] * z[i];
        const double b = 1.0 - z[i];
        s += 100.0 * a * a + b * b;
      }
      return s;
    }
    case TestFunction::kRastrigin: {
      double s = 10.0 * double(d);
      for (double v : z) s += v * v - 10.0 * std::cos(two_pi * v);
      return s;
    }
    case TestFunction::kAckley: {
      double sq = 0.0, cs = 0.0;
      for (double v : z) {
        sq += v * v;
        cs += std::cos(two_pi * v);
      }
      return -20.0 * std::exp(-0.2 * std::sqrt(sq / double(d))) - std::exp(cs / double(d)) + 20.0 + std::numbers::e;
    }
    case TestFunction::kGriewank: {
      double s = 0.0, p = 1.0;
      for (std::size_t i = 0; i < d; ++i) {
        s += z[i] * z[i];
        p *= std::cos(z[i] / std::sqrt(double(i + 1)));
      }
      return 1.0 + s / 4000.0 - p;
    }
  }
  return 0.0;
}

TestProblem::TestProblem(TestFunction function, std::size_t dim, std::optional<std::uint64_t> shift_seed)
    : function_(function), dim_(dim), shift_seed_(shift_seed) {
  if (dim == 0) throw std::invalid_argument("test problem: dimension must be >= 1");
  if (function == TestFunction::kRosenbrock && dim < 2) {
    throw std::invalid_argument("test problem: rosenbrock needs dimension >= 2, got " + std::to_string(dim));
  }
  switch (function) {
    case TestFunction::kRosenbrock:
      lower_ = -5.0, upper_ = 10.0;
      break;
    case TestFunction::kAckley:
      lower_ = -32.768, upper_ = 32.768;
      break;
    case TestFunction::kGriewank:
      lower_ = -600.0, upper_ = 600.0;
      break;
    default:
      lower_ = -5.12, upper_ = 5.12;
      break;
  }
  const double natural = function == TestFunction::kRosenbrock ? 1.0 : 0.0;
  offset_.assign(dim, 0.0);
  minimizer_.assign(dim, natural);
  if (shift_seed) {
    const double w = upper_ - lower_;
    for (std::size_t i = 0; i < dim; ++i) {
      RandomStream stream(*shift_seed, 0, i, StreamPurpose::kProblemShift);
      minimizer_[i] = stream.uniform(lower_ + 0.25 * w, upper_ - 0.25 * w);
      offset_[i] = minimizer_[i] - natural;
    }
  }
}

std::string TestProblem::name() const {
  std::string out = to_string(function_) + "-" + std::to_string(dim_);
  if (shift_seed_) out += "-shift" + std::to_string(*shift_seed_);
  return out;
}

double TestProblem::operator()(std::span<const double> x) const {
  if (x.size() != dim_) {
    throw std::invalid_argument("test problem " + name() + ": got a point of dimension " + std::to_string(x.size()));
  }
  // Small fixed-size buffer for the usual dimensions; no allocation in the common case.
  constexpr std::size_t kStack = 64;
  double stack[kStack];
  std::vector<double> heap;
  double* z = stack;
  if (dim_ > kStack) {
    heap.resize(dim_);
    z = heap.data();
  }
  for (std::size_t i = 0; i < dim_; ++i) z[i] = x[i] - offset_[i];
  return evaluate_test_function(function_, std::span<const double>(z, dim_));
}

Problem TestProblem::make_problem(std::shared_ptr<const BatchEvaluator> evaluator) const {
  if (!evaluator) evaluator = std::make_shared<SerialEvaluator>();
  BoxScaling box(std::vector<double>(dim_, lower_), std::vector<double>(dim_, upper_));
  TestProblem copy = *this;
  return Problem(std::move(box),
                 make_batch_objective([copy](std::span<const double> x) { return copy(x); }, std::move(evaluator)),
                 name());
}

}  // namespace ladrc::optimizer

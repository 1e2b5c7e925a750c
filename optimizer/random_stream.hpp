#pragma once
// Counter-keyed random streams.
//
// A stream is a xoshiro256** generator whose state is derived by SplitMix64 from a key
// (seed, iteration, index, purpose). Each particle in each iteration draws from its own
// stream, so the numbers it sees depend only on the key and never on which thread asked
// first or how many threads there are; this is what makes a seeded run bit-identical on
// 1 and N threads. `purpose` separates uses (initial positions, velocity updates,
// multi-start points, ...) so that two uses of one (iteration, index) never correlate.

#include <cstdint>

namespace ladrc::optimizer {

// Distinct purposes; values are part of the reproducibility contract, never renumber.
enum class StreamPurpose : std::uint64_t {
  kSwarmInit = 1,
  kVelocityUpdate = 2,
  kMultiStart = 3,
  kNloptStart = 4,
  kProblemShift = 5,
  kNloptSeed = 6,
  kPagmoSeed = 7,  // the pagmo2 peer's population and algorithm seeds (optimizer/pagmo/)
};

// SplitMix64 finaliser step: advances `state` and returns a well-mixed 64-bit value.
std::uint64_t splitmix64(std::uint64_t& state);

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t iteration, std::uint64_t index, StreamPurpose purpose);

  std::uint64_t next();  // xoshiro256**
  // Uniform in [0, 1) with 53 random bits.
  double uniform();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t s_[4];
};

}  // namespace ladrc::optimizer

#pragma once
// Measurement noise realised once per (seed, scenario, purpose) before any rollout, so
// that every candidate gain set of a batch sees the same noise (common random numbers)
// and the result never depends on which thread ran which rollout.

#include <cstdint>
#include <string_view>
#include <vector>

#include "plant/state.hpp"
#include "simulation/scenario.hpp"

namespace ladrc::simulation {

// Why a rollout is run; part of the random-stream key so that, say, a held-out check
// does not reuse the realisation the tuner optimised against.
enum class RolloutPurpose : std::uint64_t { kEvaluation = 1, kValidation = 2 };

// SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer, used to derive
// independent stream seeds from structured keys.
std::uint64_t mix64(std::uint64_t x);
// FNV-1a of a name, to key streams by scenario name rather than by list position.
std::uint64_t hash_name(std::string_view name);

class NoiseTable {
 public:
  NoiseTable() = default;
  // Builds steps x 12 samples of N(0, sigma_i^2) with sigma_i = level * scale_i.
  NoiseTable(const NoiseSpec& spec, const std::array<double, plant::kStateSize>& scale, std::uint64_t scenario_key,
             RolloutPurpose purpose, int steps);

  bool empty() const { return samples_.empty(); }
  // The noise added to the measurement at control period k (zero past the table's end).
  const double* at(int k) const { return &samples_[static_cast<std::size_t>(k) * plant::kStateSize]; }
  int steps() const { return steps_; }

 private:
  std::vector<double> samples_;
  int steps_ = 0;
};

}  // namespace ladrc::simulation

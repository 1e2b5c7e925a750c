#include "simulation/noise_table.hpp"

#include <cmath>
#include <numbers>

namespace ladrc::simulation {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {

// A counter-based uniform in (0, 1): sample n of a stream is mix64(stream + n), so the
// realisation is a pure function of its key (no generator state to share or order).
double uniform_open(std::uint64_t stream, std::uint64_t n) {
  const std::uint64_t bits = mix64(stream ^ mix64(n)) >> 11;  // 53 random bits
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

}  // namespace

NoiseTable::NoiseTable(const NoiseSpec& spec, const std::array<double, plant::kStateSize>& scale,
                       std::uint64_t scenario_key, RolloutPurpose purpose, int steps)
    : samples_(static_cast<std::size_t>(steps) * plant::kStateSize, 0.0), steps_(steps) {
  const std::uint64_t stream =
      mix64(mix64(spec.seed) ^ mix64(scenario_key + 0x51ed2701ULL) ^ static_cast<std::uint64_t>(purpose));
  // Box-Muller written out rather than std::normal_distribution, whose output differs
  // between standard libraries: a seed must mean the same noise everywhere.
  for (int signal = 0; signal < plant::kStateSize; ++signal) {
    if (!spec.applies[signal]) continue;
    const double sigma = spec.level * scale[signal];
    if (sigma == 0.0) continue;
    const std::uint64_t signal_stream = mix64(stream + static_cast<std::uint64_t>(signal) * 0x632be59bd9b4e019ULL);
    for (int k = 0; k < steps; ++k) {
      const double u1 = uniform_open(signal_stream, 2 * static_cast<std::uint64_t>(k));
      const double u2 = uniform_open(signal_stream, 2 * static_cast<std::uint64_t>(k) + 1);
      const double normal = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
      samples_[static_cast<std::size_t>(k) * plant::kStateSize + signal] = sigma * normal;
    }
  }
}

}  // namespace ladrc::simulation

#include "optimizer/random_stream.hpp"

namespace ladrc::optimizer {
namespace {

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

// Mixes one key word into the running hash; each word goes through a full SplitMix64
// round so that keys differing in one bit of one word give unrelated states.
std::uint64_t mix_in(std::uint64_t hash, std::uint64_t word) {
  std::uint64_t state = hash ^ (word + 0x9e3779b97f4a7c15ULL);
  return splitmix64(state);
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t iteration, std::uint64_t index, StreamPurpose purpose) {
  std::uint64_t hash = mix_in(0x6c616472632d7475ULL, seed);  // "ladrc-tu"
  hash = mix_in(hash, iteration);
  hash = mix_in(hash, index);
  hash = mix_in(hash, static_cast<std::uint64_t>(purpose));
  for (auto& word : s_) word = splitmix64(hash);
  // xoshiro's only bad state is all zeros; SplitMix64 outputs make that practically
  // impossible, but guard it anyway since it would be a silent constant stream.
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;
}

std::uint64_t RandomStream::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform() { return double(next() >> 11) * 0x1.0p-53; }

}  // namespace ladrc::optimizer

#pragma once
// Lanes: kLanes doubles, one per rollout of a lane group (simulation/batched_rollout.cpp),
// stored as SIMD registers. Every operation is element-wise IEEE arithmetic -- lane l of
// a + b is exactly a[l] + b[l] in double -- so a law written once over its scalar type
// (control/eso.hpp, ladrc.hpp, fault_processor.hpp, mixer.hpp, plant/quadrotor_plant.hpp)
// and instantiated with Lanes gives per lane the bits of its double instantiation.
//
// The laws call select, clamp, min, max, is_finite and sin_cos_of unqualified: for double
// they find control/scalar_ops.hpp and control/sin_cos.hpp, for Lanes the overloads below
// (argument-dependent lookup). A comparison gives a Mask; a scalar branch becomes a select.
//
// Why not one wide GCC vector (vector_size(64)) or plain arrays left to the auto-vectoriser:
// GCC splits wide-vector arithmetic into machine registers but turns wide-vector comparisons
// and selections into scalar compare-and-branch code, and the auto-vectoriser gives up on
// loops whose selections it reads as conditional stores. So a Lanes is an array of
// machine-width chunks (two doubles with SSE2, the x86-64 baseline; four when compiled with
// AVX, eight with AVX-512, e.g. LADRC_NATIVE=ON on a machine that has them), and comparisons
// and selections are spelled out per chunk.
//
// Header-only, for the simulator's lane code (never installed with the runtime); no
// allocation.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "control/sin_cos.hpp"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace ladrc::simulation::lanes {

inline constexpr int kLanes = 8;
#if defined(__AVX512F__)
inline constexpr int kChunk = 8;
#elif defined(__AVX__)
inline constexpr int kChunk = 4;
#else
inline constexpr int kChunk = 2;
#endif
inline constexpr int kChunks = kLanes / kChunk;
static_assert(kLanes % kChunk == 0, "lanes fill whole chunks");

typedef double Chunk __attribute__((vector_size(kChunk * sizeof(double))));
typedef std::int64_t ChunkMask __attribute__((vector_size(kChunk * sizeof(double))));

// A true/false per lane (all ones / zero bits, as the comparisons produce).
struct Mask {
  ChunkMask c[kChunks];

  Mask() = default;
  // The same truth in every lane: what a scalar bool of the law becomes.
  explicit Mask(bool v) {
    for (ChunkMask& x : c) x = ChunkMask{} + (v ? -1 : 0);
  }
  bool operator[](int l) const { return c[l / kChunk][l % kChunk] != 0; }
  void set(int l, bool v) { c[l / kChunk][l % kChunk] = v ? -1 : 0; }
  static Mask none() { return Mask(false); }
  bool any() const {
    for (int l = 0; l < kLanes; ++l) {
      if ((*this)[l]) return true;
    }
    return false;
  }
};

struct Lanes {
  Chunk c[kChunks];

  Lanes() = default;
  // v in every lane: what a constant of the law (T(0.5)) becomes.
  explicit Lanes(double v) {
    for (Chunk& x : c) x = Chunk{} + v;
  }
  double operator[](int l) const { return c[l / kChunk][l % kChunk]; }
  void set(int l, double v) { c[l / kChunk][l % kChunk] = v; }
  static Lanes all(double v) { return Lanes(v); }
  static Lanes load(const double* p) {
    Lanes x;
    std::memcpy(&x.c, p, sizeof x.c);
    return x;
  }
  void store(double* p) const { std::memcpy(p, &c, sizeof c); }
};

namespace detail {
// Chunk i of an operand: a Lanes' own chunk, or a double as is (GCC's vector extension
// broadcasts it in the operation).
inline const Chunk& chunk(const Lanes& a, int i) { return a.c[i]; }
inline double chunk(double a, int) { return a; }
inline const ChunkMask& chunk(const Mask& a, int i) { return a.c[i]; }

// An operator applies to Lanes with Lanes or double, and to two Masks.
template <class A, class B>
inline constexpr bool kLaneOperands = (std::is_same_v<A, Lanes> && std::is_same_v<B, Lanes>) ||
                                      (std::is_same_v<A, Lanes> && std::is_same_v<B, double>) ||
                                      (std::is_same_v<A, double> && std::is_same_v<B, Lanes>);
template <class A, class B>
using IfLaneOperands = std::enable_if_t<kLaneOperands<A, B>, int>;

// Out r with r.c[i] = op(chunk i of each operand): one machine operation per chunk.
template <class Out, class Op, class... In>
inline Out per_chunk(Op op, const In&... in) {
  Out r;
  for (int i = 0; i < kChunks; ++i) r.c[i] = op(chunk(in, i)...);
  return r;
}
}  // namespace detail

// The arithmetic and comparison operators, each for (Lanes, Lanes), (Lanes, double) and
// (double, Lanes); a comparison gives a Mask.
#define LADRC_LANES_OPERATOR(op, Result)                                                         \
  template <class A, class B, detail::IfLaneOperands<A, B> = 0>                                  \
  inline Result operator op(const A& a, const B& b) {                                            \
    return detail::per_chunk<Result>([](const auto& x, const auto& y) { return x op y; }, a, b); \
  }
LADRC_LANES_OPERATOR(+, Lanes)
LADRC_LANES_OPERATOR(-, Lanes)
LADRC_LANES_OPERATOR(*, Lanes)
LADRC_LANES_OPERATOR(/, Lanes)
LADRC_LANES_OPERATOR(<, Mask)
LADRC_LANES_OPERATOR(<=, Mask)
LADRC_LANES_OPERATOR(>, Mask)
LADRC_LANES_OPERATOR(>=, Mask)
LADRC_LANES_OPERATOR(==, Mask)
LADRC_LANES_OPERATOR(!=, Mask)
#undef LADRC_LANES_OPERATOR

template <class B, detail::IfLaneOperands<Lanes, B> = 0>
inline Lanes& operator+=(Lanes& a, const B& b) {
  return a = a + b;
}
template <class B, detail::IfLaneOperands<Lanes, B> = 0>
inline Lanes& operator-=(Lanes& a, const B& b) {
  return a = a - b;
}
inline Lanes operator-(const Lanes& a) {
  return detail::per_chunk<Lanes>([](const Chunk& x) { return -x; }, a);
}

inline Mask operator&(const Mask& a, const Mask& b) {
  return detail::per_chunk<Mask>([](const ChunkMask& x, const ChunkMask& y) { return x & y; }, a, b);
}
inline Mask operator|(const Mask& a, const Mask& b) {
  return detail::per_chunk<Mask>([](const ChunkMask& x, const ChunkMask& y) { return x | y; }, a, b);
}
inline Mask& operator&=(Mask& a, const Mask& b) { return a = a & b; }
inline Mask& operator|=(Mask& a, const Mask& b) { return a = a | b; }
inline Mask operator!(const Mask& a) {
  return detail::per_chunk<Mask>([](const ChunkMask& x) { return ~x; }, a);
}
inline Mask operator~(const Mask& a) { return !a; }

// Per lane m ? a : b; both sides are already computed values.
inline Lanes select(const Mask& m, const Lanes& a, const Lanes& b) {
  Lanes r;
  for (int i = 0; i < kChunks; ++i) r.c[i] = m.c[i] ? a.c[i] : b.c[i];
  return r;
}
inline Mask select(const Mask& m, const Mask& a, const Mask& b) { return (m & a) | (~m & b); }

// |x| by clearing the sign bit (std::abs on double does the same).
inline Lanes abs(const Lanes& x) {
  Lanes r;
  for (int i = 0; i < kChunks; ++i) r.c[i] = (Chunk)((ChunkMask)x.c[i] & std::numeric_limits<std::int64_t>::max());
  return r;
}
// std::isfinite per lane: false for inf and NaN.
inline Mask is_finite(const Lanes& x) { return abs(x) <= std::numeric_limits<double>::max(); }
// control::all_finite per lane: the same sum of the differences x - x in the same order, lane
// by lane, but one chunk's chain at a time. Written generically over the Lanes operators the
// compiler loads every value first and spills most of them (half the guard's code).
template <class... More>
inline Mask all_finite(const Lanes& first, const More&... more) {
  static_assert((std::is_same_v<More, Lanes> && ...), "lanes with lanes");
  Mask m;
  for (int i = 0; i < kChunks; ++i) {
    Chunk sum = first.c[i] - first.c[i];
    ((sum = sum + (more.c[i] - more.c[i])), ...);
    m.c[i] = sum == sum;
  }
  return m;
}
// control/scalar_ops.hpp's clamp, max and min per lane (libstdc++'s comparisons, so that NaN
// passes as it does there).
inline Lanes clamp(const Lanes& v, const Lanes& lo, const Lanes& hi) {
  return select(v < lo, lo, select(hi < v, hi, v));
}
inline Lanes clamp(const Lanes& v, double lo, double hi) { return clamp(v, Lanes(lo), Lanes(hi)); }
inline Lanes max(const Lanes& a, const Lanes& b) { return select(a < b, b, a); }
inline Lanes min(const Lanes& a, const Lanes& b) { return select(b < a, b, a); }
// std::sqrt per lane, one machine square root per chunk: IEEE sqrt is correctly rounded, so
// sqrtpd gives each lane the bits of the scalar sqrtsd (NaN in, NaN out). Not through set():
// eight narrow stores read back as wide chunks stall on store forwarding.
inline Lanes sqrt(const Lanes& x) {
  Lanes r;
#if defined(__SSE2__)
  for (int i = 0; i < kChunks; ++i) {
#if defined(__AVX512F__)
    r.c[i] = (Chunk)_mm512_sqrt_pd((__m512d)x.c[i]);
#elif defined(__AVX__)
    r.c[i] = (Chunk)_mm256_sqrt_pd((__m256d)x.c[i]);
#else
    r.c[i] = (Chunk)_mm_sqrt_pd((__m128d)x.c[i]);
#endif
  }
#else
  for (int l = 0; l < kLanes; ++l) r.set(l, std::sqrt(x[l]));
#endif
  return r;
}

// control::sin_cos over N lanes: the branch-free kernel for all of them (a vectorisable
// loop), then the rare lanes outside the kernel's range again through the scalar call. Lane l
// equals control::sin_cos(x[l]) exactly (tests/lanes_test.cpp). __restrict: the three arrays
// never overlap, and without that promise the loops would need overlap checks.
template <int N>
inline void sin_cos_lanes(const double* __restrict x, double* __restrict s, double* __restrict c) {
  // Kept a loop (unroll 1): fully unrolled, each inlined call was 2-3 kB of the lane period's
  // code, which must fit the instruction cache (docs/benchmarks.md, issue 15).
#pragma GCC unroll 1
  for (int l = 0; l < N; ++l) {
    const control::SinCos v = control::sin_cos_reduced(x[l]);
    s[l] = v.sin;
    c[l] = v.cos;
  }
  // Out of range (or NaN) iff the bits of |x| exceed those of the limit: the difference then
  // wraps and sets the top bit. An integer OR reduction, which the compiler vectorises where
  // a reduction over comparisons would not be.
  const std::uint64_t limit_bits = control::sin_cos_detail::bits(control::kSinCosReduceLimit);
  constexpr std::uint64_t kAbsMask = ~(std::uint64_t{1} << 63);
  std::uint64_t far = 0;
  for (int l = 0; l < N; ++l) far |= limit_bits - (control::sin_cos_detail::bits(x[l]) & kAbsMask);
  if (far >> 63) {
    for (int l = 0; l < N; ++l) {
      if (!(std::abs(x[l]) <= control::kSinCosReduceLimit)) {
        s[l] = std::sin(x[l]);
        c[l] = std::cos(x[l]);
      }
    }
  }
}

// control::sin_cos_of for Lanes, the overload the laws reach for a lane value.
inline control::SinCosOf<Lanes> sin_cos_of(const Lanes& x) {
  alignas(64) double xs[kLanes], s[kLanes], c[kLanes];
  x.store(xs);
  sin_cos_lanes<kLanes>(xs, s, c);
  return {Lanes::load(s), Lanes::load(c)};
}

// control::sin_cos_of of three angles for Lanes: the kernel once over their 3 kLanes values,
// a loop the compiler keeps rolled, where three calls of the one-angle form would inline three
// unrolled copies (the lane period's code must fit the instruction cache, docs/benchmarks.md).
inline std::array<control::SinCosOf<Lanes>, 3> sin_cos_of(const Lanes& a, const Lanes& b, const Lanes& c) {
  alignas(64) double xs[3 * kLanes], s[3 * kLanes], co[3 * kLanes];
  a.store(xs);
  b.store(xs + kLanes);
  c.store(xs + 2 * kLanes);
  sin_cos_lanes<3 * kLanes>(xs, s, co);
  return {{{Lanes::load(s), Lanes::load(co)},
           {Lanes::load(s + kLanes), Lanes::load(co + kLanes)},
           {Lanes::load(s + 2 * kLanes), Lanes::load(co + 2 * kLanes)}}};
}

}  // namespace ladrc::simulation::lanes

#pragma once
// Lanes: kLanes doubles, one per rollout of a lane group (simulation/batched_rollout.cpp),
// stored as SIMD registers. Every operation is element-wise IEEE arithmetic -- lane l of
// a + b is exactly a[l] + b[l] in double -- so code written with Lanes gives per lane the
// bits of the same code written with double.
//
// Why not one wide GCC vector (vector_size(64)) or plain arrays left to the auto-vectoriser:
// GCC splits wide-vector arithmetic into machine registers but turns wide-vector comparisons
// and selections into scalar compare-and-branch code, and the auto-vectoriser gives up on
// loops whose selections it reads as conditional stores. So a Lanes is an array of
// machine-width chunks (two doubles with SSE2, the x86-64 baseline; four when compiled with
// AVX, eight with AVX-512, e.g. LADRC_NATIVE=ON on a machine that has them), and comparisons
// and selections are spelled out per chunk.
//
// Header-only, for the lane code of objectives/; no allocation.

#include <cstdint>
#include <cstring>
#include <limits>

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

  bool operator[](int l) const { return c[l / kChunk][l % kChunk] != 0; }
  void set(int l, bool v) { c[l / kChunk][l % kChunk] = v ? -1 : 0; }
  static Mask none() {
    Mask m;
    for (ChunkMask& x : m.c) x = ChunkMask{};
    return m;
  }
  bool any() const {
    for (int l = 0; l < kLanes; ++l) {
      if ((*this)[l]) return true;
    }
    return false;
  }
};

struct Lanes {
  Chunk c[kChunks];

  double operator[](int l) const { return c[l / kChunk][l % kChunk]; }
  void set(int l, double v) { c[l / kChunk][l % kChunk] = v; }
  static Lanes all(double v) {
    Lanes x;
    for (int l = 0; l < kLanes; ++l) x.set(l, v);
    return x;
  }
  static Lanes load(const double* p) {
    Lanes x;
    std::memcpy(&x.c, p, sizeof x.c);
    return x;
  }
  void store(double* p) const { std::memcpy(p, &c, sizeof c); }
};

#define LADRC_LANES_BINARY(op)                                   \
  inline Lanes operator op(const Lanes& a, const Lanes& b) {     \
    Lanes r;                                                     \
    for (int i = 0; i < kChunks; ++i) r.c[i] = a.c[i] op b.c[i]; \
    return r;                                                    \
  }                                                              \
  inline Lanes operator op(const Lanes& a, double b) {           \
    Lanes r;                                                     \
    for (int i = 0; i < kChunks; ++i) r.c[i] = a.c[i] op b;      \
    return r;                                                    \
  }                                                              \
  inline Lanes operator op(double a, const Lanes& b) {           \
    Lanes r;                                                     \
    for (int i = 0; i < kChunks; ++i) r.c[i] = a op b.c[i];      \
    return r;                                                    \
  }                                                              \
  inline Lanes& operator op##=(Lanes& a, const Lanes& b) { return a = a op b; }
LADRC_LANES_BINARY(+)
LADRC_LANES_BINARY(-)
LADRC_LANES_BINARY(*)
LADRC_LANES_BINARY(/)
#undef LADRC_LANES_BINARY

inline Lanes operator-(const Lanes& a) {
  Lanes r;
  for (int i = 0; i < kChunks; ++i) r.c[i] = -a.c[i];
  return r;
}

#define LADRC_LANES_COMPARE(op)                                  \
  inline Mask operator op(const Lanes& a, const Lanes& b) {      \
    Mask m;                                                      \
    for (int i = 0; i < kChunks; ++i) m.c[i] = a.c[i] op b.c[i]; \
    return m;                                                    \
  }                                                              \
  inline Mask operator op(const Lanes& a, double b) {            \
    Mask m;                                                      \
    for (int i = 0; i < kChunks; ++i) m.c[i] = a.c[i] op b;      \
    return m;                                                    \
  }
LADRC_LANES_COMPARE(<)
LADRC_LANES_COMPARE(<=)
LADRC_LANES_COMPARE(>)
LADRC_LANES_COMPARE(>=)
LADRC_LANES_COMPARE(==)
LADRC_LANES_COMPARE(!=)
#undef LADRC_LANES_COMPARE

#define LADRC_MASK_BINARY(op)                                    \
  inline Mask operator op(const Mask& a, const Mask& b) {        \
    Mask m;                                                      \
    for (int i = 0; i < kChunks; ++i) m.c[i] = a.c[i] op b.c[i]; \
    return m;                                                    \
  }                                                              \
  inline Mask& operator op##=(Mask& a, const Mask& b) { return a = a op b; }
LADRC_MASK_BINARY(&)
LADRC_MASK_BINARY(|)
#undef LADRC_MASK_BINARY

inline Mask operator~(const Mask& a) {
  Mask m;
  for (int i = 0; i < kChunks; ++i) m.c[i] = ~a.c[i];
  return m;
}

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
// std::clamp and std::max with libstdc++'s comparisons, so that NaN passes as it does there:
// clamp(v, lo, hi) = v < lo ? lo : (hi < v ? hi : v), max(a, b) = a < b ? b : a.
inline Lanes clamp(const Lanes& v, const Lanes& lo, const Lanes& hi) {
  return select(v < lo, lo, select(hi < v, hi, v));
}
inline Lanes clamp(const Lanes& v, double lo, double hi) { return clamp(v, Lanes::all(lo), Lanes::all(hi)); }
inline Lanes max_of(const Lanes& a, const Lanes& b) { return select(a < b, b, a); }

}  // namespace ladrc::simulation::lanes

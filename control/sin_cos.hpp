#pragma once
// sin and cos of one angle at once, in plain double arithmetic without branches or calls, so
// that it inlines into scalar code and vectorises when a simulator calls the branch-free
// kernel (sin_cos_reduced) in a loop over rollouts. Everything that takes a sine or cosine in
// a rollout uses it -- the plant (12 per RK4 step, half the plant's instructions as library
// calls), the cascade's yaw rotation, the fault processor's tilt -- so that a rollout gives
// the same bits however it is batched, and so that results do not depend on which variant of
// the C library's sin the machine dispatches to. It lives in control/ because the controller
// runtime uses it (for double; float keeps std::sin and std::cos); plant/ includes it from
// here.
//
// Method (Cody and Waite's reduction, then polynomials on a quarter period):
//   k = nearest integer to x 2/pi,  r = x - k pi/2 in [-pi/4, pi/4],
//   pi/2 in three parts P1 + P2 + P3: P1 and P2 have 32 significant bits, so k P1 and k P2
//   are exact for |k| < 2^21, and the parts sum to pi/2 within 1.1e-37;
//   sin r = r + r u S(u),  cos r = 1 - u/2 + u^2 C(u),  u = r^2, S and C of degree 5
//   (evaluated in Estrin's form);
//   then the quadrant k mod 4 swaps sin and cos and flips their signs.
// The coefficients are Chebyshev fits (mpmath.chebyfit, 200-bit arithmetic) of
// (sin sqrt(u) - sqrt(u)) / u^1.5 and (cos sqrt(u) - 1 + u/2) / u^2 on [0, (pi/4)^2], rounded
// to double; their approximation error is below 1e-17 (sin) and 5e-19 (cos) on the quarter
// period. Measured against long double sinl/cosl (tests/sin_cos_test.cpp): at most 1.5 units
// in the last place for |x| <= 100 and 2.5 for |x| <= 1e6, also next to the zeros of sin and
// cos (the reduction keeps r's relative accuracy there); beyond 1e6 (and for inf, NaN)
// sin_cos falls back to std::sin and std::cos. glibc's sin and cos differ from it in the last
// bit for about 3 % of angles in [-1, 1]. No sign of zero is promised: sin(-0) is +0.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ladrc::control {

template <class T>
struct SinCosOf {
  T sin;
  T cos;
};
using SinCos = SinCosOf<double>;

namespace sin_cos_detail {
// std::bit_cast without C++20 (the runtime compiles as C++17); compilers turn it into a move.
inline std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
inline double from_bits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
}  // namespace sin_cos_detail

// Largest |x| [rad] the reduction handles exactly enough: |k| <= 1e6 * 2/pi < 2^20.
inline constexpr double kSinCosReduceLimit = 1e6;

// sin and cos of r in [-pi/4, pi/4]: the polynomials, evaluated in Estrin's form (pairs of
// terms combined by powers of u, not one long Horner chain) because the plant's RK4 stages wait
// on these values: the dependency chain is half as long.
inline SinCos sin_cos_quarter(double r) {
  const double u = r * r;
  const double u2 = u * u;
  const double u4 = u2 * u2;
  const double sp =
      ((-0x1.5555555555555p-3 + 0x1.1111111110bb2p-7 * u) + u2 * (-0x1.a01a019e83aaep-13 + 0x1.71de37968a100p-19 * u)) +
      u4 * (-0x1.ae600b02b6262p-26 + 0x1.5e0b19f8b1451p-33 * u);
  const double cp = ((0x1.5555555555555p-5 + -0x1.6c16c16c16967p-10 * u) +
                     u2 * (0x1.a01a019f4eb01p-16 + -0x1.27e4fa17da09ep-22 * u)) +
                    u4 * (0x1.1eeb68e93b64cp-29 + -0x1.907da367a37cbp-37 * u);
  // 1 - u/2 rounds by up to half a unit of a result near 0.7; (1 - w) - u/2 is that rounding
  // error exactly (Sterbenz), carried into the small term.
  const double half_u = 0.5 * u;
  const double w = 1.0 - half_u;
  return {r + (r * u) * sp, w + (((1.0 - w) - half_u) + u2 * cp)};
}

// The branch-free kernel. Valid for |x| <= kSinCosReduceLimit; for inf or NaN it returns NaN.
inline SinCos sin_cos_reduced(double x) {
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kP1 = 0x1.921fb544p+0;
  constexpr double kP2 = 0x1.0b4611a6p-34;
  constexpr double kP3 = 0x1.3198a2e037073p-69;
  // Adding 1.5 2^52 rounds to the nearest integer (the unit in the last place is 1 there)
  // and leaves k mod 2^51 in the low bits of the sum.
  constexpr double kRound = 0x1.8p52;
  const double shifted = x * kTwoOverPi + kRound;
  const double k = shifted - kRound;
  // k P1 and k P2 are exact and so is x - k P1 (Sterbenz); near a zero of sin or cos the
  // second difference is exact too, so r keeps its relative accuracy there.
  const double r = ((x - k * kP1) - k * kP2) - k * kP3;
  const SinCos v = sin_cos_quarter(r);
  const double s = v.sin, c = v.cos;
  // Quadrant q = k mod 4: sin x = (s, c, -s, -c)[q], cos x = (c, -s, -c, s)[q]. Done on the
  // bit patterns so that the selection stays branch-free and vectorises.
  using sin_cos_detail::bits;
  using sin_cos_detail::from_bits;
  const std::uint64_t q = bits(shifted);
  const std::uint64_t swap = std::uint64_t{0} - (q & 1u);  // all ones in odd quadrants
  const std::uint64_t sin_sign = (q & 2u) << 62;
  const std::uint64_t cos_sign = ((q + 1u) & 2u) << 62;
  const std::uint64_t sb = bits(s);
  const std::uint64_t cb = bits(c);
  return {from_bits(((sb & ~swap) | (cb & swap)) ^ sin_sign), from_bits(((cb & ~swap) | (sb & swap)) ^ cos_sign)};
}

// |x| below this [rad] gives k = 0 (|x| 2/pi < 0.497): the reduction returns r = x and the
// quadrant selection leaves both values as they are, so sin_cos_quarter(x) is the same result.
inline constexpr double kSinCosNoReduction = 0.78;

// Scalar entry: small angles (attitude, usually yaw) skip the reduction's dependency chain.
// The same bits as sin_cos_reduced wherever both apply.
inline SinCos sin_cos(double x) {
  if (std::abs(x) < kSinCosNoReduction) return sin_cos_quarter(x);
  if (!(std::abs(x) <= kSinCosReduceLimit)) return {std::sin(x), std::cos(x)};
  return sin_cos_reduced(x);
}

// The runtime's entry point for float and double: this kernel for double, the C library
// otherwise. The laws call it unqualified, so that a simulator's lane type brings its own.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
SinCosOf<T> sin_cos_of(T x) {
  if constexpr (std::is_same_v<T, double>) {
    return sin_cos(x);
  } else {
    return {std::sin(x), std::cos(x)};
  }
}

// Three angles at once (the plant's attitude), each exactly as sin_cos_of(x) gives it. A lane
// type's overload runs its vectorised kernel once over all three: one copy of the kernel's
// code in the derivative instead of three.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
std::array<SinCosOf<T>, 3> sin_cos_of(T a, T b, T c) {
  return {sin_cos_of(a), sin_cos_of(b), sin_cos_of(c)};
}

}  // namespace ladrc::control

#pragma once
// sin and cos of one angle at once, in plain double arithmetic without branches or calls, so
// that the compiler vectorises it when it is called in a loop over rollout lanes
// (objectives/batched_rollout.hpp) and inlines it into the scalar plant: the plant's 12
// sin/cos per RK4 step were half its instructions as library calls (docs/benchmarks.md).
// Scalar and lane code run the very same operations, so a rollout gives the same bits
// either way.
//
// Method (Cody and Waite's reduction, then polynomials on a quarter period):
//   k = nearest integer to x 2/pi,  r = x - k pi/2 in [-pi/4, pi/4],
//   pi/2 in three parts P1 + P2 + P3: P1 and P2 have 32 significant bits, so k P1 and k P2
//   are exact for |k| < 2^21, and the parts sum to pi/2 within 1.1e-37;
//   sin r = r + r u S(u),  cos r = 1 - u/2 + u^2 C(u),  u = r^2, S and C of degree 5;
//   then the quadrant k mod 4 swaps sin and cos and flips their signs.
// The coefficients are Chebyshev fits (mpmath.chebyfit, 200-bit arithmetic) of
// (sin sqrt(u) - sqrt(u)) / u^1.5 and (cos sqrt(u) - 1 + u/2) / u^2 on [0, (pi/4)^2], rounded
// to double; their approximation error is below 1e-17 (sin) and 5e-19 (cos) on the quarter
// period. Measured against long double sinl/cosl (tests/sin_cos_test.cpp): at most 1.5 units
// in the last place for |x| <= 100 and 2.5 for |x| <= 1e6, also next to the zeros of sin and
// cos (the reduction keeps r's relative accuracy there); beyond 1e6 (and for inf, NaN)
// sin_cos falls back to std::sin and std::cos. glibc's sin and cos differ from it in the last
// bit for about 3 % of angles in [-1, 1]. No sign of zero is promised: sin(-0) is +0.

#include <bit>
#include <cmath>
#include <cstdint>

namespace ladrc::plant {

struct SinCos {
  double sin;
  double cos;
};

// Largest |x| [rad] the reduction handles exactly enough: |k| <= 1e6 * 2/pi < 2^20.
inline constexpr double kSinCosReduceLimit = 1e6;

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
  const double u = r * r;
  const double sp =
      -0x1.5555555555555p-3 +
      u * (0x1.1111111110bb2p-7 +
           u * (-0x1.a01a019e83aaep-13 +
                u * (0x1.71de37968a100p-19 + u * (-0x1.ae600b02b6262p-26 + u * 0x1.5e0b19f8b1451p-33))));
  const double cp =
      0x1.5555555555555p-5 +
      u * (-0x1.6c16c16c16967p-10 +
           u * (0x1.a01a019f4eb01p-16 +
                u * (-0x1.27e4fa17da09ep-22 + u * (0x1.1eeb68e93b64cp-29 + u * -0x1.907da367a37cbp-37))));
  const double s = r + (r * u) * sp;
  // 1 - u/2 rounds by up to half a unit of a result near 0.7; (1 - w) - u/2 is that rounding
  // error exactly (Sterbenz), carried into the small term.
  const double half_u = 0.5 * u;
  const double w = 1.0 - half_u;
  const double c = w + (((1.0 - w) - half_u) + (u * u) * cp);
  // Quadrant q = k mod 4: sin x = (s, c, -s, -c)[q], cos x = (c, -s, -c, s)[q]. Done on the
  // bit patterns so that the selection stays branch-free and vectorises.
  const std::uint64_t q = std::bit_cast<std::uint64_t>(shifted);
  const std::uint64_t swap = std::uint64_t{0} - (q & 1u);  // all ones in odd quadrants
  const std::uint64_t sin_sign = (q & 2u) << 62;
  const std::uint64_t cos_sign = ((q + 1u) & 2u) << 62;
  const std::uint64_t sb = std::bit_cast<std::uint64_t>(s);
  const std::uint64_t cb = std::bit_cast<std::uint64_t>(c);
  return {std::bit_cast<double>(((sb & ~swap) | (cb & swap)) ^ sin_sign),
          std::bit_cast<double>(((cb & ~swap) | (sb & swap)) ^ cos_sign)};
}

inline SinCos sin_cos(double x) {
  if (!(std::abs(x) <= kSinCosReduceLimit)) return {std::sin(x), std::cos(x)};
  return sin_cos_reduced(x);
}

// sin_cos over N lanes: the kernel for all of them (a vectorisable loop), then the rare lanes
// outside the kernel's range again through sin_cos. Lane l equals sin_cos(x[l]) exactly.
template <int N>
inline void sin_cos_lanes(const double* __restrict x, double* __restrict s, double* __restrict c) {
  for (int l = 0; l < N; ++l) {
    const SinCos v = sin_cos_reduced(x[l]);
    s[l] = v.sin;
    c[l] = v.cos;
  }
  // Out of range (or NaN) iff the bits of |x| exceed those of the limit: the difference then
  // wraps and sets the top bit. An integer OR reduction, which the compiler vectorises where
  // a reduction over comparisons would not be.
  constexpr std::uint64_t kLimitBits = std::bit_cast<std::uint64_t>(kSinCosReduceLimit);
  constexpr std::uint64_t kAbsMask = ~(std::uint64_t{1} << 63);
  std::uint64_t far = 0;
  for (int l = 0; l < N; ++l) far |= kLimitBits - (std::bit_cast<std::uint64_t>(x[l]) & kAbsMask);
  if (far >> 63) {
    for (int l = 0; l < N; ++l) {
      if (!(std::abs(x[l]) <= kSinCosReduceLimit)) {
        s[l] = std::sin(x[l]);
        c[l] = std::cos(x[l]);
      }
    }
  }
}

}  // namespace ladrc::plant

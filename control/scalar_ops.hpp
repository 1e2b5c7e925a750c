#pragma once
// The element-wise operations the runtime's laws are written against, for float and double.
//
// Why not std::clamp, std::max and `if`: the laws (ESO, LADRC, fault processor, mixer) are
// templates that the simulator also instantiates with a type holding one value per rollout
// (simulation/lanes.hpp), where a branch on a value cannot exist. There a comparison gives a
// mask and a branch becomes both sides computed and one selected per element. Written with
// these names, one law serves both: a call on a lane type finds that type's overloads by
// argument-dependent lookup, a call on float or double finds these. Each has the semantics
// of its std counterpart to the bit (NaN included), so the runtime's numbers are unchanged:
//   select(m, a, b) = m ? a : b
//   clamp(v, lo, hi) = v < lo ? lo : (hi < v ? hi : v)    (libstdc++'s std::clamp)
//   max(a, b) = a < b ? b : a,  min(a, b) = b < a ? b : a (std::max, std::min)
// MaskOf<T> is what a comparison of two T gives: bool here.
//
// Header-only, standard library only.

#include <cmath>
#include <type_traits>
#include <utility>

#include "attributes.hpp"

namespace ladrc::control {

template <class T>
using MaskOf = decltype(std::declval<T>() < std::declval<T>());

namespace scalar_ops_detail {
template <class T>
using IfScalar = std::enable_if_t<std::is_floating_point_v<T>, int>;
}  // namespace scalar_ops_detail

template <class T, scalar_ops_detail::IfScalar<T> = 0>
constexpr T select(bool m, T a, T b) {
  return m ? a : b;
}
constexpr bool select(bool m, bool a, bool b) { return m ? a : b; }

template <class T, scalar_ops_detail::IfScalar<T> = 0>
constexpr T clamp(T v, T lo, T hi) {
  return v < lo ? lo : (hi < v ? hi : v);
}

template <class T, scalar_ops_detail::IfScalar<T> = 0>
constexpr T max(T a, T b) {
  return a < b ? b : a;
}

template <class T, scalar_ops_detail::IfScalar<T> = 0>
constexpr T min(T a, T b) {
  return b < a ? b : a;
}

template <class T, scalar_ops_detail::IfScalar<T> = 0>
bool is_finite(T v) {
  return std::isfinite(v);
}

// Whether every value is finite (per element for a lane type): x - x is +0 for a finite x and
// NaN for inf and NaN, and a sum holding a NaN is NaN, so the sum of the differences equals
// itself exactly when all the values are finite. The same truth as all_true(is_finite(a),
// is_finite(b), ...), at two operations a value instead of four for a lane type.
template <class V, class... More>
LADRC_ALWAYS_INLINE constexpr auto all_finite(const V& first, const More&... more) {
  V sum = first - first;
  ((sum = sum + (more - more)), ...);
  return sum == sum;
}

// Every (all_true) or any (any_true) of several truths, each evaluated in full as & and | do
// (a lane type has no single truth to stop at), for bool and a lane mask alike. Spelled as a
// call so that a compiler does not read a bitwise & of two calls on bools as a mistaken &&
// (clang's -Wbitwise-instead-of-logical).
template <class M, class... More>
constexpr M all_true(M first, More... more) {
  ((first = first & more), ...);
  return first;
}
template <class M, class... More>
constexpr M any_true(M first, More... more) {
  ((first = first | more), ...);
  return first;
}

}  // namespace ladrc::control
